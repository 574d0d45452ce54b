#include "widgets/stage_names.h"

#include <QCoreApplication>

namespace nesy::widgets {

QString stageDisplayName(session::Stage stage) {
  using session::Stage;
  switch (stage) {
    case Stage::Perceive:
      return QCoreApplication::translate("Stage", "perceive");
    case Stage::Describe:
      return QCoreApplication::translate("Stage", "describe");
    case Stage::Formulate:
      return QCoreApplication::translate("Stage", "formulate");
    case Stage::Check:
      return QCoreApplication::translate("Stage", "check");
    case Stage::Plan:
      return QCoreApplication::translate("Stage", "plan");
    case Stage::Translate:
      return QCoreApplication::translate("Stage", "translate");
    case Stage::CheckCode:
      return QCoreApplication::translate("Stage", "check-code");
    case Stage::DryRun:
      return QCoreApplication::translate("Stage", "dry-run");
    case Stage::Approve:
      return QCoreApplication::translate("Stage", "approve");
    case Stage::Dispatch:
      return QCoreApplication::translate("Stage", "dispatch");
  }
  return {};
}

}  // namespace nesy::widgets
