#pragma once

#include <QDialog>
#include <QHash>
#include <QString>
#include <QStringList>

#include "widgets/operator_settings.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSettings;
class QSpinBox;
class QTabWidget;

namespace nesy::widgets {

// Settings… (issue 9): how the operator window builds its pipeline, in tabs — LLM, Planner,
// Pipeline, Perception, Execution, Interface. Every choice list comes from core's
// registries (llm::backend_names, planner::planners, pipeline::detector_names, …), so a
// new planner shows up here without a change. Fields that do not apply to the chosen
// backend, detector or executor are disabled. Malformed values are flagged on their field
// (property "invalid", the message as tooltip) and listed under the tabs; OK stays
// disabled until there are none. Choices a run cannot use yet are warned of, not refused.
//
// The API key is never asked for: the operator names the environment variable that holds
// it, and the dialog says whether it is set in this environment, never what it holds.
class SettingsDialog : public QDialog {
  Q_OBJECT

 public:
  // Shows what `store` holds (OperatorSettings::load); accepting saves the fields there.
  explicit SettingsDialog(QSettings& store, QWidget* parent = nullptr);

  // What the fields say now.
  [[nodiscard]] OperatorSettings settings() const;
  void setSettings(const OperatorSettings& settings);

  // "Field: message" for every value that keeps OK disabled; empty when OK is enabled.
  [[nodiscard]] QStringList problems() const { return problems_; }
  [[nodiscard]] QPushButton* okButton() const;

  void accept() override;  // saves to the store, then closes

 private:
  QWidget* buildLlmTab();
  QWidget* buildPlannerTab();
  QWidget* buildPipelineTab();
  QWidget* buildPerceptionTab();
  QWidget* buildExecutionTab();
  QWidget* buildInterfaceTab();
  // The chosen planner's options, one row each: a combo for a fixed set of choices, else text.
  void showPlannerOptions(const std::string& planner, const planner::PlannerOptions& values);
  // Enables the fields that apply, refreshes the key's indicator, flags what is malformed.
  void refresh();
  // The operator chose a provider: its base URL and key variable become the fields' values.
  void applyProviderDefaults();
  // The provider row under the combo: the chosen preset's (or the URL's) key header, token
  // limit field and quirks.
  void showProviderRow(const pipeline::PartsSpec& spec);
  void flag(QWidget* field, const QString& message);
  [[nodiscard]] QString fieldLabel(const std::string& field) const;

  QSettings& store_;
  QStringList problems_;
  QHash<QString, QWidget*> fields_;  // PartsSpec member name → its widget
  bool loading_ = false;             // setSettings is filling the fields

  QTabWidget* tabs_ = nullptr;
  // LLM
  QComboBox* backend_ = nullptr;
  QComboBox* provider_ = nullptr;
  QLabel* providerRow_ = nullptr;     // ours, translated: key header, token limit
  QLabel* providerQuirks_ = nullptr;  // core's table line, in English as core has it
  QLineEdit* baseUrl_ = nullptr;
  QLineEdit* model_ = nullptr;
  QLineEdit* apiKeyEnv_ = nullptr;
  QLabel* apiKeyStatus_ = nullptr;
  QComboBox* reasoningEffort_ = nullptr;
  QComboBox* imageDetail_ = nullptr;
  QCheckBox* stream_ = nullptr;
  QLineEdit* cassette_ = nullptr;
  QPushButton* browseCassette_ = nullptr;
  QLineEdit* seed_ = nullptr;
  QLineEdit* record_ = nullptr;
  // Planner
  QComboBox* planner_ = nullptr;
  QLabel* plannerDoc_ = nullptr;
  QDoubleSpinBox* timeLimit_ = nullptr;
  QWidget* plannerOptionsBox_ = nullptr;
  QFormLayout* plannerOptions_ = nullptr;
  // Pipeline
  QSpinBox* maxReplans_ = nullptr;
  QCheckBox* fallback_ = nullptr;
  QCheckBox* closedLoop_ = nullptr;
  QComboBox* faults_ = nullptr;
  QDoubleSpinBox* repair_ = nullptr;
  // Perception
  QComboBox* detector_ = nullptr;
  QLineEdit* detectorUrl_ = nullptr;
  QComboBox* camera_ = nullptr;
  // Execution
  QComboBox* executor_ = nullptr;
  QLineEdit* leftController_ = nullptr;
  QLineEdit* rightController_ = nullptr;
  // Interface
  QComboBox* language_ = nullptr;

  QLabel* problemsLabel_ = nullptr;
  QLabel* warningsLabel_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace nesy::widgets
