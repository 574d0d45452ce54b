#pragma once

// The two questions the window asks before an arm may move (docs/operator-window.md): Approve,
// with the approval summary, and Dispatch, naming where it goes. Both default to Cancel, so
// Enter alone neither approves nor moves an arm.

#include <QString>

#include "pipeline/pipeline_settings.h"

class QWidget;

namespace nesy::widgets {

// What Dispatch sends to: the simulated cell, or each UR controller's address.
[[nodiscard]] QString dispatchTargetText(const pipeline::PipelineSettings& settings);

// True: the operator approved (or chose Dispatch).
[[nodiscard]] bool askApproval(QWidget* parent, const QString& summary);
[[nodiscard]] bool askDispatch(QWidget* parent, const QString& target);

}  // namespace nesy::widgets
