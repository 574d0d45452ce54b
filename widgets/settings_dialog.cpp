#include "widgets/settings_dialog.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFont>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QRegularExpressionValidator>
#include <QSettings>
#include <QSpinBox>
#include <QStyle>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <limits>
#include <string_view>

#include "llm/http_settings.h"
#include "llm/provider.h"

namespace nesy::widgets {
namespace {

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

// A registry's names as combo items: the name as data, a readable label when one is known
// (a name added to the registry later still shows, as itself).
void fill(QComboBox* combo, const std::vector<std::string>& names, const QHash<QString, QString>& labels) {
  for (const std::string& name : names) combo->addItem(labels.value(q(name), q(name)), q(name));
}

void select(QComboBox* combo, const std::string& name) {
  const int at = combo->findData(q(name));
  if (at >= 0) combo->setCurrentIndex(at);
}

std::string current(const QComboBox* combo) {
  return combo->currentData().toString().toStdString();
}

QLineEdit* lineEdit(QWidget* parent, const char* objectName, const QString& tip) {
  auto* edit = new QLineEdit(parent);
  edit->setObjectName(QString::fromLatin1(objectName));
  edit->setToolTip(tip);
  edit->setClearButtonEnabled(true);
  return edit;
}

QComboBox* comboBox(QWidget* parent, const char* objectName, const QString& tip) {
  auto* combo = new QComboBox(parent);
  combo->setObjectName(QString::fromLatin1(objectName));
  combo->setToolTip(tip);
  return combo;
}

const QString kInvalidMark = QStringLiteral("invalidMark");

}  // namespace

SettingsDialog::SettingsDialog(QSettings& store, QWidget* parent) : QDialog(parent), store_(store) {
  setObjectName(QStringLiteral("settingsDialog"));
  setWindowTitle(tr("Settings"));

  auto* layout = new QVBoxLayout(this);
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName(QStringLiteral("settingsTabs"));
  tabs_->addTab(buildLlmTab(), tr("&LLM"));
  tabs_->addTab(buildPlannerTab(), tr("Pla&nner"));
  tabs_->addTab(buildPipelineTab(), tr("&Pipeline"));
  tabs_->addTab(buildPerceptionTab(), tr("Pe&rception"));
  tabs_->addTab(buildExecutionTab(), tr("E&xecution"));
  tabs_->addTab(buildInterfaceTab(), tr("&Interface"));
  layout->addWidget(tabs_);

  problemsLabel_ = new QLabel(this);
  problemsLabel_->setObjectName(QStringLiteral("problemsLabel"));
  problemsLabel_->setWordWrap(true);
  problemsLabel_->setTextFormat(Qt::PlainText);
  QFont bold = problemsLabel_->font();  // what blocks OK stands out from the warnings below
  bold.setBold(true);
  problemsLabel_->setFont(bold);
  layout->addWidget(problemsLabel_);
  warningsLabel_ = new QLabel(this);
  warningsLabel_->setObjectName(QStringLiteral("warningsLabel"));
  warningsLabel_->setWordWrap(true);
  warningsLabel_->setTextFormat(Qt::PlainText);
  layout->addWidget(warningsLabel_);

  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons_->setObjectName(QStringLiteral("settingsButtons"));
  connect(buttons_, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &SettingsDialog::reject);
  layout->addWidget(buttons_);

  fields_ = {{QStringLiteral("llm"), backend_},
             {QStringLiteral("base_url"), baseUrl_},
             {QStringLiteral("model"), model_},
             {QStringLiteral("api_key_env"), apiKeyEnv_},
             {QStringLiteral("provider"), provider_},
             {QStringLiteral("reasoning_effort"), reasoningEffort_},
             {QStringLiteral("image_detail"), imageDetail_},
             {QStringLiteral("cassette"), cassette_},
             {QStringLiteral("seed"), seed_},
             {QStringLiteral("record"), record_},
             {QStringLiteral("planner"), planner_},
             {QStringLiteral("planner_options"), plannerOptionsBox_},
             {QStringLiteral("planner_time_limit"), timeLimit_},
             {QStringLiteral("max_replans"), maxReplans_},
             {QStringLiteral("sim_faults"), faults_},
             {QStringLiteral("repair_probability"), repair_},
             {QStringLiteral("detector"), detector_},
             {QStringLiteral("detector_url"), detectorUrl_},
             {QStringLiteral("camera"), camera_},
             {QStringLiteral("executor"), executor_},
             {QStringLiteral("left_controller"), leftController_},
             {QStringLiteral("right_controller"), rightController_}};

  OperatorSettings saved;
  saved.load(store_);
  setSettings(saved);
  // Wide enough that a provider's row and its quirks take two lines each (room for five is
  // kept, above); still well inside a 1280x720 screen.
  resize(sizeHint().expandedTo(QSize(fontMetrics().averageCharWidth() * 90, 0)));
}

QWidget* SettingsDialog::buildLlmTab() {
  auto* tab = new QWidget(this);
  auto* form = new QFormLayout(tab);

  backend_ = comboBox(tab, "backendCombo", tr("Which LLM answers the pipeline's prompts"));
  fill(backend_, llm::backend_names(),
       {{QStringLiteral("sim"), tr("Simulated (no model; answers are labelled simulated)")},
        {QStringLiteral("http"), tr("HTTP (an OpenAI-compatible endpoint)")},
        {QStringLiteral("replay"), tr("Replay a recorded cassette")}});
  form->addRow(tr("&Backend:"), backend_);

  // The presets of core's table (llm::providers()); the empty choice lets the base URL's
  // host decide, as `nesyplan run` does without --provider.
  provider_ = comboBox(tab, "providerCombo",
                       tr("Which OpenAI-compatible service the endpoint is: how the key travels, which token "
                          "limit it takes, what it refuses. Choosing one fills in its URL and key variable."));
  provider_->addItem(tr("From the URL"), QString());
  const QHash<QString, QString> providerTitles = {{QStringLiteral("llamacpp"), tr("llama.cpp server")},
                                                  {QStringLiteral("gemini"), tr("Gemini (OpenAI-compatible)")},
                                                  {QStringLiteral("anthropic"), tr("Anthropic (OpenAI-compatible)")},
                                                  {QStringLiteral("custom"), tr("Other OpenAI-compatible server")}};
  for (const llm::Provider& p : llm::providers()) {
    const QString id = QString::fromUtf8(p.id.data(), static_cast<qsizetype>(p.id.size()));
    provider_->addItem(
        providerTitles.value(id, QString::fromUtf8(p.title.data(), static_cast<qsizetype>(p.title.size()))), id);
  }
  form->addRow(tr("Pro&vider:"), provider_);
  auto* providerBox = new QWidget(tab);
  auto* providerLayout = new QVBoxLayout(providerBox);
  providerLayout->setContentsMargins(0, 0, 0, 0);
  providerLayout->setSpacing(0);
  providerRow_ = new QLabel(providerBox);
  providerRow_->setObjectName(QStringLiteral("providerRowLabel"));
  providerRow_->setWordWrap(true);
  providerRow_->setTextFormat(Qt::PlainText);
  providerQuirks_ = new QLabel(providerBox);
  providerQuirks_->setObjectName(QStringLiteral("providerQuirksLabel"));
  providerQuirks_->setWordWrap(true);
  providerQuirks_->setTextFormat(Qt::PlainText);
  QFont aside = providerQuirks_->font();  // core's note on the service, apart from our line
  aside.setItalic(true);
  providerQuirks_->setFont(aside);
  providerLayout->addWidget(providerRow_);
  providerLayout->addWidget(providerQuirks_);
  providerLayout->addStretch(1);
  // Room for the longest row (two lines each) from the start: a wrapped label that grows in a
  // dialog already shown does not make the dialog taller, it overlaps the next row.
  providerBox->setMinimumHeight(providerRow_->fontMetrics().lineSpacing() * 5 + 4);
  form->addRow(QString(), providerBox);

  baseUrl_ = lineEdit(tab, "baseUrlEdit",
                      tr("The endpoint's prefix; /chat/completions is appended (e.g. https://api.openai.com/v1)"));
  form->addRow(tr("Base &URL:"), baseUrl_);
  model_ = lineEdit(tab, "modelEdit", tr("The model requests are addressed to; empty for the default"));
  form->addRow(tr("&Model:"), model_);

  apiKeyEnv_ = lineEdit(tab, "apiKeyEnvEdit",
                        tr("The NAME of the environment variable holding the API key. The key itself is never "
                           "typed here or saved; empty sends no key (local servers)."));
  apiKeyEnv_->setPlaceholderText(tr("e.g. OPENAI_API_KEY"));
  apiKeyStatus_ = new QLabel(tab);
  apiKeyStatus_->setObjectName(QStringLiteral("apiKeyStatusLabel"));
  apiKeyStatus_->setToolTip(tr("Whether the variable is set in this program's environment (its value is not shown)"));
  auto* keyRow = new QHBoxLayout;
  keyRow->addWidget(apiKeyEnv_, 1);
  keyRow->addWidget(apiKeyStatus_);
  form->addRow(tr("API &key variable:"), keyRow);
  // QFormLayout gives a label a buddy only for a widget row; the mnemonic should reach the edit.
  if (auto* label = qobject_cast<QLabel*>(form->labelForField(keyRow))) label->setBuddy(apiKeyEnv_);

  reasoningEffort_ = comboBox(tab, "reasoningEffortCombo",
                              tr("Sent as reasoning_effort to models that think before they answer (o-series, "
                                 "GPT-5, …); not sent: the model's default"));
  reasoningEffort_->addItem(tr("Not sent"), QString());
  for (const std::string& effort : llm::reasoning_efforts()) reasoningEffort_->addItem(q(effort), q(effort));
  form->addRow(tr("Reasoning &effort:"), reasoningEffort_);
  imageDetail_ = comboBox(tab, "imageDetailCombo",
                          tr("The camera image's detail for the model: low sends it at 512 pixels (fewer tokens), "
                             "high and auto within the provider's limits"));
  fill(imageDetail_, llm::image_details(), {});
  form->addRow(tr("Image &detail:"), imageDetail_);
  stream_ = new QCheckBox(tr("S&tream replies: show each reply in the attempts as it arrives"), tab);
  stream_->setObjectName(QStringLiteral("streamCheck"));
  stream_->setToolTip(
      tr("Ask the server for the reply as it is written (server-sent events); STOP ends it at once. "
         "Off, the reply comes whole."));
  form->addRow(stream_);

  cassette_ = lineEdit(tab, "cassetteEdit", tr("The cassette (*.cassette.json) whose recorded answers are replayed"));
  browseCassette_ = new QPushButton(tr("Bro&wse…"), tab);
  browseCassette_->setObjectName(QStringLiteral("browseCassetteButton"));
  browseCassette_->setToolTip(tr("Choose a cassette file"));
  connect(browseCassette_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Replay cassette"), cassette_->text(),
                                                      tr("Cassettes (*.cassette.json);;All files (*)"));
    if (!file.isEmpty()) cassette_->setText(file);
  });
  auto* cassetteRow = new QHBoxLayout;
  cassetteRow->addWidget(cassette_, 1);
  cassetteRow->addWidget(browseCassette_);
  form->addRow(tr("&Cassette:"), cassetteRow);
  if (auto* label = qobject_cast<QLabel*>(form->labelForField(cassetteRow))) label->setBuddy(cassette_);

  seed_ = lineEdit(tab, "seedEdit", tr("The simulator's seed: the same seed gives the same answers and faults"));
  seed_->setValidator(new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9]{1,20}")), seed_));
  seed_->setClearButtonEnabled(false);
  form->addRow(tr("&Seed:"), seed_);

  record_ = lineEdit(tab, "recordEdit", tr("Append every exchange to this cassette, to replay it later; empty: none"));
  form->addRow(tr("&Record to:"), record_);

  connect(backend_, &QComboBox::currentIndexChanged, this, &SettingsDialog::refresh);
  connect(provider_, &QComboBox::currentIndexChanged, this, [this] {
    if (loading_) return;
    applyProviderDefaults();
    refresh();
  });
  for (QComboBox* c : {reasoningEffort_, imageDetail_})
    connect(c, &QComboBox::currentIndexChanged, this, &SettingsDialog::refresh);
  connect(stream_, &QCheckBox::toggled, this, &SettingsDialog::refresh);
  for (QLineEdit* e : {baseUrl_, model_, apiKeyEnv_, cassette_, seed_, record_})
    connect(e, &QLineEdit::textChanged, this, &SettingsDialog::refresh);
  return tab;
}

QWidget* SettingsDialog::buildPlannerTab() {
  auto* tab = new QWidget(this);
  auto* form = new QFormLayout(tab);
  planner_ = comboBox(tab, "plannerCombo", tr("The planner that solves the checked problem"));
  for (const planner::PlannerInfo& p : planner::planners()) {
    planner_->addItem(q(p.name), q(p.name));
    planner_->setItemData(planner_->count() - 1, q(p.doc), Qt::ToolTipRole);
  }
  form->addRow(tr("&Planner:"), planner_);
  plannerDoc_ = new QLabel(tab);
  plannerDoc_->setObjectName(QStringLiteral("plannerDocLabel"));
  plannerDoc_->setWordWrap(true);
  form->addRow(QString(), plannerDoc_);

  timeLimit_ = new QDoubleSpinBox(tab);
  timeLimit_->setObjectName(QStringLiteral("timeLimitSpin"));
  timeLimit_->setToolTip(tr("Seconds per planner run; past it the run fails as planner.limit"));
  timeLimit_->setRange(0.1, 86400);
  timeLimit_->setDecimals(1);
  timeLimit_->setSuffix(tr(" s"));
  form->addRow(tr("&Time limit:"), timeLimit_);

  plannerOptionsBox_ = new QWidget(tab);
  plannerOptionsBox_->setObjectName(QStringLiteral("plannerOptionsBox"));
  plannerOptions_ = new QFormLayout(plannerOptionsBox_);
  plannerOptions_->setContentsMargins(0, 0, 0, 0);
  form->addRow(plannerOptionsBox_);

  connect(planner_, &QComboBox::currentIndexChanged, this, [this] {
    if (loading_) return;
    // Options the new planner shares with the old one (the heuristic) keep their values.
    showPlannerOptions(current(planner_), settings().parts.planner_options);
    refresh();
  });
  return tab;
}

void SettingsDialog::showPlannerOptions(const std::string& name, const planner::PlannerOptions& values) {
  while (plannerOptions_->rowCount() > 0) plannerOptions_->removeRow(0);
  const planner::PlannerInfo* info = planner::find_planner(name);
  plannerDoc_->setText(info != nullptr ? q(info->doc) : QString());
  if (info == nullptr) return;
  for (const planner::PlannerOption& o : info->options) {
    const auto given = values.find(o.name);
    const QString objectName = QStringLiteral("plannerOption_") + q(o.name);
    QWidget* field = nullptr;
    if (!o.choices.empty()) {
      auto* combo = new QComboBox(plannerOptionsBox_);
      for (const std::string& c : o.choices) combo->addItem(q(c), q(c));
      select(combo, o.default_value);
      if (given != values.end()) select(combo, given->second);
      connect(combo, &QComboBox::currentIndexChanged, this, &SettingsDialog::refresh);
      field = combo;
    } else {
      auto* edit = new QLineEdit(plannerOptionsBox_);
      edit->setPlaceholderText(o.default_value.empty() ? tr("none") : tr("default: %1").arg(q(o.default_value)));
      if (given != values.end()) edit->setText(q(given->second));
      connect(edit, &QLineEdit::textChanged, this, &SettingsDialog::refresh);
      field = edit;
    }
    field->setObjectName(objectName);
    field->setProperty("plannerOption", q(o.name));
    field->setToolTip(q(o.doc));  // core's registry documents its options in English
    plannerOptions_->addRow(q(o.name) + QLatin1Char(':'), field);
  }
}

QWidget* SettingsDialog::buildPipelineTab() {
  auto* tab = new QWidget(this);
  auto* form = new QFormLayout(tab);
  maxReplans_ = new QSpinBox(tab);
  maxReplans_->setObjectName(QStringLiteral("maxReplansSpin"));
  maxReplans_->setToolTip(tr("Re-prompts per loop after the first answer (the paper: 4)"));
  maxReplans_->setRange(0, 100);
  form->addRow(tr("&Max replans:"), maxReplans_);

  fallback_ = new QCheckBox(tr("&Fallback to the built-in translator"), tab);
  fallback_->setObjectName(QStringLiteral("fallbackCheck"));
  fallback_->setToolTip(tr("After the LLM's program attempts, try the deterministic plan-to-program translator"));
  form->addRow(fallback_);
  closedLoop_ = new QCheckBox(tr("&Closed loop: look at the cell after every primitive"), tab);
  closedLoop_->setObjectName(QStringLiteral("closedLoopCheck"));
  closedLoop_->setToolTip(tr("While executing, compare the camera's view with the plan after each primitive"));
  form->addRow(closedLoop_);

  faults_ = comboBox(tab, "faultProfileCombo", tr("Simulator: which faults it injects into its answers"));
  fill(faults_, pipeline::fault_profile_names(),
       {{QStringLiteral("paper"), tr("The paper's rates (Table 1)")}, {QStringLiteral("none"), tr("None")}});
  form->addRow(tr("Fault &profile:"), faults_);
  repair_ = new QDoubleSpinBox(tab);
  repair_->setObjectName(QStringLiteral("repairSpin"));
  repair_->setToolTip(tr("Simulator: the chance that an answer to a fix request removes the fault"));
  repair_->setRange(0, 1);
  repair_->setDecimals(2);
  repair_->setSingleStep(0.05);
  form->addRow(tr("&Repair probability:"), repair_);

  connect(faults_, &QComboBox::currentIndexChanged, this, &SettingsDialog::refresh);
  return tab;
}

QWidget* SettingsDialog::buildPerceptionTab() {
  auto* tab = new QWidget(this);
  auto* form = new QFormLayout(tab);
  detector_ = comboBox(tab, "detectorCombo", tr("What finds the blocks in the camera's frame"));
  fill(detector_, pipeline::detector_names(),
       {{QStringLiteral("colour"), tr("Built-in colour detector")},
        {QStringLiteral("http"), tr("HTTP detector (a Grounded-SAM-style server)")}});
  form->addRow(tr("&Detector:"), detector_);
  detectorUrl_ =
      lineEdit(tab, "detectorUrlEdit", tr("The detector server's endpoint, e.g. http://127.0.0.1:8000/detect"));
  form->addRow(tr("Detector &URL:"), detectorUrl_);
  camera_ = comboBox(tab, "cameraCombo", tr("The simulated camera's size, WIDTHxHEIGHT (64x36 to 8192x8192)"));
  camera_->setEditable(true);
  for (const char* size : {"1280x720", "848x480", "640x360", "1920x1080"}) camera_->addItem(QString::fromLatin1(size));
  form->addRow(tr("&Camera resolution:"), camera_);

  connect(detector_, &QComboBox::currentIndexChanged, this, &SettingsDialog::refresh);
  connect(detectorUrl_, &QLineEdit::textChanged, this, &SettingsDialog::refresh);
  connect(camera_, &QComboBox::currentTextChanged, this, &SettingsDialog::refresh);
  return tab;
}

QWidget* SettingsDialog::buildExecutionTab() {
  auto* tab = new QWidget(this);
  auto* form = new QFormLayout(tab);
  executor_ = comboBox(tab, "executorCombo", tr("What carries out an approved program"));
  fill(executor_, pipeline::executor_names(),
       {{QStringLiteral("sim"), tr("Simulated cell")}, {QStringLiteral("ur"), tr("UR controllers (two real arms)")}});
  form->addRow(tr("&Executor:"), executor_);
  // Empty is allowed: the arm's controller is then the scene file's (settings beat the scene).
  const QString tip =
      tr("This arm's UR controller: host, host:script_port or host:script_port:rtde_port, e.g. "
         "192.168.1.10:30002:30004 (an IPv6 address in brackets, [fe80::1]:30002). A port not given is "
         "the controller's default: 30002 for scripts, 30004 for RTDE. Leave it empty to use the address "
         "the scene file gives for this arm.");
  const QString placeholder = tr("host[:script_port[:rtde_port]] — empty: the scene file's");
  leftController_ = lineEdit(tab, "leftControllerEdit", tip);
  leftController_->setPlaceholderText(placeholder);
  form->addRow(tr("&Left arm controller:"), leftController_);
  rightController_ = lineEdit(tab, "rightControllerEdit", tip);
  rightController_->setPlaceholderText(placeholder);
  form->addRow(tr("&Right arm controller:"), rightController_);

  connect(executor_, &QComboBox::currentIndexChanged, this, &SettingsDialog::refresh);
  for (QLineEdit* e : {leftController_, rightController_})
    connect(e, &QLineEdit::textChanged, this, &SettingsDialog::refresh);
  return tab;
}

QWidget* SettingsDialog::buildInterfaceTab() {
  auto* tab = new QWidget(this);
  auto* form = new QFormLayout(tab);
  language_ = comboBox(tab, "languageCombo", tr("The interface's language; applies the next time NeSyPlan starts"));
  const QStringList codes = OperatorSettings::languageCodes();
  const QHash<QString, QString> names = {
      {QString(), tr("System default")}, {QStringLiteral("en"), tr("English")}, {QStringLiteral("ko"), tr("Korean")}};
  for (const QString& code : codes) language_->addItem(names.value(code, code), code);
  form->addRow(tr("&Language:"), language_);
  return tab;
}

OperatorSettings SettingsDialog::settings() const {
  OperatorSettings out;
  pipeline::PartsSpec& p = out.parts;
  p.llm = current(backend_);
  p.base_url = baseUrl_->text().trimmed().toStdString();
  if (const QString model = model_->text().trimmed(); !model.isEmpty()) p.model = model.toStdString();
  p.api_key_env = apiKeyEnv_->text().trimmed().toStdString();
  p.provider = current(provider_);
  p.reasoning_effort = current(reasoningEffort_);
  p.image_detail = current(imageDetail_);
  p.stream = stream_->isChecked();
  p.cassette = cassette_->text().trimmed().toStdString();
  bool ok = false;
  if (const qulonglong seed = seed_->text().toULongLong(&ok); ok) p.seed = seed;
  // A replay cannot be recorded: the field is off for it and does not count.
  p.record = p.llm == "replay" ? std::string() : record_->text().trimmed().toStdString();

  p.planner = current(planner_);
  p.planner_time_limit = timeLimit_->value();
  p.planner_options.clear();
  for (int row = 0; row < plannerOptions_->rowCount(); ++row) {
    QWidget* field = plannerOptions_->itemAt(row, QFormLayout::FieldRole)->widget();
    const std::string name = field->property("plannerOption").toString().toStdString();
    if (const auto* combo = qobject_cast<QComboBox*>(field)) {
      p.planner_options[name] = current(combo);
    } else if (const auto* edit = qobject_cast<QLineEdit*>(field); !edit->text().trimmed().isEmpty()) {
      p.planner_options[name] = edit->text().trimmed().toStdString();  // empty: the option's default
    }
  }

  p.replanning.max_replans = maxReplans_->value();
  p.replanning.fallback_translator = fallback_->isChecked();
  p.closed_loop = closedLoop_->isChecked();
  p.sim_faults = current(faults_);
  p.repair_probability = repair_->value();

  p.detector = current(detector_);
  p.detector_url = detectorUrl_->text().trimmed().toStdString();
  p.camera = camera_->currentText().trimmed().toStdString();

  p.executor = current(executor_);
  p.left_controller = leftController_->text().trimmed().toStdString();
  p.right_controller = rightController_->text().trimmed().toStdString();

  out.language = language_->currentData().toString();
  return out;
}

void SettingsDialog::setSettings(const OperatorSettings& s) {
  loading_ = true;
  const pipeline::PartsSpec& p = s.parts;
  select(backend_, p.llm);
  baseUrl_->setText(q(p.base_url));
  model_->setText(p.model ? q(*p.model) : QString());
  apiKeyEnv_->setText(q(p.api_key_env));
  select(provider_, p.provider);
  select(reasoningEffort_, p.reasoning_effort);
  select(imageDetail_, p.image_detail);
  stream_->setChecked(p.stream);
  cassette_->setText(q(p.cassette));
  seed_->setText(QString::number(p.seed));
  record_->setText(q(p.record));
  select(planner_, p.planner);
  showPlannerOptions(p.planner, p.planner_options);
  timeLimit_->setValue(p.planner_time_limit);
  maxReplans_->setValue(p.replanning.max_replans);
  fallback_->setChecked(p.replanning.fallback_translator);
  closedLoop_->setChecked(p.closed_loop);
  select(faults_, p.sim_faults);
  repair_->setValue(p.repair_probability);
  select(detector_, p.detector);
  detectorUrl_->setText(q(p.detector_url));
  camera_->setCurrentText(q(p.camera));
  select(executor_, p.executor);
  leftController_->setText(q(p.left_controller));
  rightController_->setText(q(p.right_controller));
  language_->setCurrentIndex(std::max(0, language_->findData(s.language)));
  loading_ = false;
  refresh();
}

QPushButton* SettingsDialog::okButton() const {
  return buttons_->button(QDialogButtonBox::Ok);
}

void SettingsDialog::refresh() {
  if (loading_) return;
  const OperatorSettings s = settings();
  const pipeline::PartsSpec& p = s.parts;
  const bool sim = p.llm == llm::kSimulatedBackend, http = p.llm == "http", replay = p.llm == "replay";
  baseUrl_->setEnabled(http);
  apiKeyEnv_->setEnabled(http);
  apiKeyStatus_->setEnabled(http);
  provider_->setEnabled(http);
  providerRow_->setEnabled(http);
  providerQuirks_->setEnabled(http);
  reasoningEffort_->setEnabled(http);
  imageDetail_->setEnabled(http);
  // A replay plays a reply back as it was recorded, streamed or not.
  stream_->setEnabled(!replay);
  showProviderRow(p);
  model_->setEnabled(http || replay);
  model_->setPlaceholderText(replay ? tr("the cassette's model") : tr("default: %1").arg(q(llm::HttpSettings{}.model)));
  cassette_->setEnabled(replay);
  browseCassette_->setEnabled(replay);
  seed_->setEnabled(sim);
  record_->setEnabled(!replay);
  faults_->setEnabled(sim);
  repair_->setEnabled(sim);
  detectorUrl_->setEnabled(p.detector == "http");
  leftController_->setEnabled(p.executor == "ur");
  rightController_->setEnabled(p.executor == "ur");

  // Whether the key's variable is set, looked up now; its value never leaves the environment.
  if (p.api_key_env.empty()) {
    apiKeyStatus_->setText(tr("no key is sent"));
  } else {
    apiKeyStatus_->setText(pipeline::environment_has(p.api_key_env) ? tr("set in this environment")
                                                                    : tr("not set in this environment"));
  }

  for (QWidget* field : fields_) flag(field, QString());
  problems_.clear();
  const auto report = [this](const std::string& field, const QString& message) {
    flag(fields_.value(q(field)), message);
    problems_ << tr("%1: %2").arg(fieldLabel(field), message);
  };
  bool seedOk = false;
  (void)seed_->text().toULongLong(&seedOk);
  if (sim && !seedOk) report("seed", tr("not a whole number from 0 to %1").arg(std::numeric_limits<qulonglong>::max()));
  static const QRegularExpression kVariable(QStringLiteral("^[A-Za-z_][A-Za-z0-9_]*$"));
  if (http && !p.api_key_env.empty() && !kVariable.match(q(p.api_key_env)).hasMatch())
    report("api_key_env", tr("'%1' is not an environment variable's name").arg(q(p.api_key_env)));
  for (const pipeline::PartsError& e : pipeline::check_parts_spec(p)) {
    // One problem per field: the dialog's own stricter check has already said it.
    if (const QWidget* w = fields_.value(q(e.field)); w != nullptr && w->property("invalid").toBool()) continue;
    report(e.field, q(e.message));
  }
  problemsLabel_->setText(problems_.join(QLatin1Char('\n')));
  problemsLabel_->setVisible(!problems_.isEmpty());
  okButton()->setEnabled(problems_.isEmpty());

  QStringList warnings;
  for (const pipeline::PartsError& e : pipeline::unsupported_parts(p))
    warnings << tr("%1: %2").arg(fieldLabel(e.field), q(e.message));
  warningsLabel_->setText(warnings.join(QLatin1Char('\n')));
  warningsLabel_->setVisible(!warnings.isEmpty());
}

void SettingsDialog::applyProviderDefaults() {
  const llm::Provider* p = llm::find_provider(current(provider_));
  if (p == nullptr) return;  // "From the URL": the URL stays, and decides
  // The custom preset's URL is only an example: what the operator typed stays.
  if (p->id != "custom") {
    baseUrl_->setText(QString::fromUtf8(p->base_url.data(), static_cast<qsizetype>(p->base_url.size())));
    baseUrl_->setCursorPosition(0);  // the host, not the end of a long Azure path
  }
  apiKeyEnv_->setText(QString::fromUtf8(p->api_key_env.data(), static_cast<qsizetype>(p->api_key_env.size())));
}

void SettingsDialog::showProviderRow(const pipeline::PartsSpec& spec) {
  const llm::Provider* p = llm::resolve_provider(spec.provider, spec.base_url);
  if (p == nullptr) {
    providerRow_->clear();
    providerQuirks_->clear();
    return;
  }
  const auto text = [](std::string_view v) { return QString::fromUtf8(v.data(), static_cast<qsizetype>(v.size())); };
  const QString header = text(p->api_key_header);
  const QString key = header == QLatin1String("Authorization") ? tr("key as 'Authorization: Bearer'")
                                                               : tr("key in the '%1' header").arg(header);
  QString limit;
  switch (p->token_limit) {
    case llm::TokenLimitField::MaxCompletionTokens:
      limit = tr("token limit as max_completion_tokens");
      break;
    case llm::TokenLimitField::MaxTokens:
      limit = tr("token limit as max_tokens");
      break;
    case llm::TokenLimitField::ByModel:
      limit = tr("token limit by the model's name");
      break;
  }
  QStringList parts{key, limit};
  for (const auto& [name, value] : p->query) parts << tr("'%1=%2' in the query").arg(q(name), q(value));
  // The combo names a chosen preset; the one the URL picked is named here.
  const QString title = provider_->itemText(std::max(0, provider_->findData(text(p->id))));
  const QString row = parts.join(QStringLiteral(" · "));
  providerRow_->setText(spec.provider.empty() ? tr("By the URL: %1 — %2").arg(title, row) : row);
  providerQuirks_->setText(text(p->quirks));
}

void SettingsDialog::flag(QWidget* field, const QString& message) {
  if (field == nullptr) return;
  const bool invalid = !message.isEmpty();
  field->setProperty("invalid", invalid);
  // The tooltip carries the problem while there is one, the field's help otherwise.
  if (!field->property("help").isValid()) field->setProperty("help", field->toolTip());
  field->setToolTip(invalid ? message : field->property("help").toString());
  auto* edit = qobject_cast<QLineEdit*>(field);
  if (edit == nullptr) return;
  QAction* mark = edit->findChild<QAction*>(kInvalidMark);
  if (invalid && mark == nullptr) {
    mark = edit->addAction(style()->standardIcon(QStyle::SP_MessageBoxWarning), QLineEdit::TrailingPosition);
    mark->setObjectName(kInvalidMark);
  }
  if (mark != nullptr) {
    mark->setVisible(invalid);
    mark->setToolTip(message);
  }
}

QString SettingsDialog::fieldLabel(const std::string& field) const {
  static const char* const kLabels[][2] = {
      {"llm", QT_TR_NOOP("LLM backend")},
      {"base_url", QT_TR_NOOP("Base URL")},
      {"model", QT_TR_NOOP("Model")},
      {"api_key_env", QT_TR_NOOP("API key variable")},
      {"provider", QT_TR_NOOP("Provider")},
      {"reasoning_effort", QT_TR_NOOP("Reasoning effort")},
      {"image_detail", QT_TR_NOOP("Image detail")},
      {"cassette", QT_TR_NOOP("Cassette")},
      {"seed", QT_TR_NOOP("Seed")},
      {"record", QT_TR_NOOP("Record to")},
      {"planner", QT_TR_NOOP("Planner")},
      {"planner_options", QT_TR_NOOP("Planner options")},
      {"planner_time_limit", QT_TR_NOOP("Time limit")},
      {"max_replans", QT_TR_NOOP("Max replans")},
      {"sim_faults", QT_TR_NOOP("Fault profile")},
      {"repair_probability", QT_TR_NOOP("Repair probability")},
      {"detector", QT_TR_NOOP("Detector")},
      {"detector_url", QT_TR_NOOP("Detector URL")},
      {"camera", QT_TR_NOOP("Camera resolution")},
      {"executor", QT_TR_NOOP("Executor")},
      {"left_controller", QT_TR_NOOP("Left arm controller")},
      {"right_controller", QT_TR_NOOP("Right arm controller")},
  };
  for (const auto& [name, label] : kLabels) {
    if (field == name) return tr(label);
  }
  return q(field);
}

void SettingsDialog::accept() {
  refresh();
  if (!problems_.isEmpty()) return;
  settings().save(store_);
  store_.sync();
  QDialog::accept();
}

}  // namespace nesy::widgets
