#include "widgets/operator_confirmations.h"

#include <QCoreApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QStringList>

// The strings keep the translation context they were written in (translations/*.ts): each is
// QCoreApplication::translate with that context spelled out, the form lupdate reads.
namespace nesy::widgets {

QString dispatchTargetText(const pipeline::PipelineSettings& settings) {
  const auto& cell = settings.ur_cell;
  if (!cell)
    return QCoreApplication::translate("nesy::widgets::OperatorController",
                                       "the simulated cell (simulator: no real arm moves)");
  QStringList arms;
  for (const auto& [arm, endpoint] : cell->arms) {
    QString host = QString::fromStdString(endpoint.host);
    if (host.contains(QLatin1Char(':'))) host = QLatin1Char('[') + host + QLatin1Char(']');  // IPv6
    arms << QCoreApplication::translate("nesy::widgets::OperatorController", "%1 arm at %2:%3 (RTDE %4)")
                .arg(QString::fromStdString(arm), host)
                .arg(endpoint.script_port)
                .arg(endpoint.rtde_port);
  }
  return QCoreApplication::translate("nesy::widgets::OperatorController", "the UR controllers (%1): the arms move")
      .arg(arms.join(QStringLiteral(", ")));
}

bool askApproval(QWidget* parent, const QString& summary) {
  QMessageBox box(QMessageBox::Question, QCoreApplication::translate("nesy::widgets::OperatorController", "Approve"),
                  QCoreApplication::translate(
                      "nesy::widgets::OperatorController",
                      "Approve this plan, program and dry-run for dispatch? Any later edit withdraws the approval."),
                  QMessageBox::NoButton, parent);
  box.setObjectName(QStringLiteral("approvalSummary"));
  box.setInformativeText(summary);
  QPushButton* go = box.addButton(QCoreApplication::translate("nesy::widgets::OperatorController", "Approve"),
                                  QMessageBox::AcceptRole);
  // Enter must not approve: the safe button is the default (as Dispatch's).
  QPushButton* cancel = box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(cancel);
  box.setEscapeButton(cancel);
  box.exec();
  return box.clickedButton() == go;
}

bool askDispatch(QWidget* parent, const QString& target) {
  QMessageBox box(
      QMessageBox::Warning, QCoreApplication::translate("nesy::widgets::OperatorController", "Dispatch"),
      QCoreApplication::translate("nesy::widgets::OperatorController", "Dispatch the approved program to %1?")
          .arg(target),
      QMessageBox::NoButton, parent);
  box.setObjectName(QStringLiteral("dispatchConfirmation"));
  box.setInformativeText(
      QCoreApplication::translate("nesy::widgets::OperatorController", "STOP (Esc) halts both arms at any time."));
  QPushButton* go = box.addButton(QCoreApplication::translate("nesy::widgets::OperatorController", "Dispatch"),
                                  QMessageBox::AcceptRole);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(QMessageBox::Cancel);  // Return alone does not move arms
  box.exec();
  return box.clickedButton() == go;
}

}  // namespace nesy::widgets
