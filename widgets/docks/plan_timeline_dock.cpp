#include "widgets/docks/plan_timeline_dock.h"

#include "widgets/views/plan_timeline_view.h"

namespace nesy::widgets {

PlanTimelineDock::PlanTimelineDock(QWidget* parent) : QDockWidget(tr("Plan timeline"), parent) {
  setObjectName(QStringLiteral("planTimelineDock"));
  view_ = new PlanTimelineView(this);
  setWidget(view_);
}

}  // namespace nesy::widgets
