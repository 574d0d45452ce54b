// The Settings… dialog (issue 9): its choice lists are core's registries, fields follow the
// chosen backend/detector/executor, malformed values keep OK disabled, accepting persists to
// QSettings and loads back equal, no API key is ever written, and what it says builds a
// pipeline through the shared builder.
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "llm/backend_factory.h"
#include "pipeline/pipeline_parts.h"
#include "planner/heuristic.h"
#include "planner/planner_registry.h"
#include "widgets/operator_settings.h"
#include "widgets/settings_dialog.h"

using nesy::widgets::OperatorSettings;
using nesy::widgets::SettingsDialog;

namespace {

// Named for this test only; set to a secret in one test and unset after.
const char* const kKeyVariable = "NESY_TST_GUI_SETTINGS_KEY";

std::vector<std::string> comboData(const QComboBox* combo) {
  std::vector<std::string> out;
  for (int i = 0; i < combo->count(); ++i) out.push_back(combo->itemData(i).toString().toStdString());
  return out;
}

template <typename T>
T* child(const QWidget& parent, const char* name) {
  T* w = parent.findChild<T*>(QString::fromLatin1(name));
  if (w == nullptr) qFatal("no widget '%s'", name);
  return w;
}

void choose(QComboBox* combo, const char* data) {
  const int at = combo->findData(QString::fromLatin1(data));
  QVERIFY2(at >= 0, data);
  combo->setCurrentIndex(at);
}

}  // namespace

class TstGuiSettings : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  std::unique_ptr<QSettings> store_;
  std::unique_ptr<SettingsDialog> dialog_;

  QString iniPath() const { return dir_.filePath(QStringLiteral("operator.ini")); }

 private slots:
  void init() {
    QVERIFY(dir_.isValid());
    QFile::remove(iniPath());
    store_ = std::make_unique<QSettings>(iniPath(), QSettings::IniFormat);
    dialog_ = std::make_unique<SettingsDialog>(*store_);
  }

  void cleanup() {
    dialog_.reset();
    store_.reset();
    qunsetenv(kKeyVariable);
  }

  void combosListExactlyTheRegistries() {
    const SettingsDialog& d = *dialog_;
    QCOMPARE(comboData(child<QComboBox>(d, "backendCombo")), nesy::llm::backend_names());
    QCOMPARE(comboData(child<QComboBox>(d, "plannerCombo")), nesy::planner::planner_names());
    QCOMPARE(comboData(child<QComboBox>(d, "detectorCombo")), nesy::pipeline::detector_names());
    QCOMPARE(comboData(child<QComboBox>(d, "executorCombo")), nesy::pipeline::executor_names());
    QCOMPARE(comboData(child<QComboBox>(d, "faultProfileCombo")), nesy::pipeline::fault_profile_names());
    // The default planner's options are its registry entry's: the heuristic, with its choices.
    QCOMPARE(comboData(child<QComboBox>(d, "plannerOption_heuristic")), nesy::planner::heuristic_names());
    QCOMPARE(child<QComboBox>(d, "plannerOption_heuristic")->currentText(), QStringLiteral("lmcut"));
    QStringList languages;
    const auto* language = child<QComboBox>(d, "languageCombo");
    for (int i = 0; i < language->count(); ++i) languages << language->itemData(i).toString();
    QCOMPARE(languages, OperatorSettings::languageCodes());
    // Nothing saved yet: the defaults, which are valid.
    QCOMPARE(d.settings(), OperatorSettings());
    QVERIFY2(d.problems().isEmpty(), qPrintable(d.problems().join('\n')));
    QVERIFY(d.okButton()->isEnabled());
  }

  void fieldsFollowTheBackend() {
    SettingsDialog& d = *dialog_;
    auto* backend = child<QComboBox>(d, "backendCombo");
    auto* baseUrl = child<QLineEdit>(d, "baseUrlEdit");
    auto* model = child<QLineEdit>(d, "modelEdit");
    auto* keyEnv = child<QLineEdit>(d, "apiKeyEnvEdit");
    auto* seed = child<QLineEdit>(d, "seedEdit");
    auto* cassette = child<QLineEdit>(d, "cassetteEdit");
    auto* record = child<QLineEdit>(d, "recordEdit");
    auto* faults = child<QComboBox>(d, "faultProfileCombo");

    QVERIFY(seed->isEnabled() && faults->isEnabled());
    QVERIFY(!baseUrl->isEnabled() && !model->isEnabled() && !keyEnv->isEnabled() && !cassette->isEnabled());

    choose(backend, "http");
    QVERIFY(baseUrl->isEnabled() && model->isEnabled() && keyEnv->isEnabled());
    QVERIFY(!seed->isEnabled() && !faults->isEnabled() && !cassette->isEnabled());
    QVERIFY(record->isEnabled());

    choose(backend, "replay");
    QVERIFY(cassette->isEnabled() && model->isEnabled());
    QVERIFY(!baseUrl->isEnabled() && !keyEnv->isEnabled() && !seed->isEnabled() && !record->isEnabled());
    // A replay needs its cassette.
    QVERIFY(!d.okButton()->isEnabled());
    QVERIFY(cassette->property("invalid").toBool());
    cassette->setText(dir_.filePath(QStringLiteral("some.cassette.json")));
    QVERIFY(d.okButton()->isEnabled());

    choose(backend, "sim");
    QVERIFY(seed->isEnabled() && !baseUrl->isEnabled() && !cassette->isEnabled());
  }

  void detectorUrlFollowsTheDetector() {
    SettingsDialog& d = *dialog_;
    auto* url = child<QLineEdit>(d, "detectorUrlEdit");
    auto* warnings = child<QLabel>(d, "warningsLabel");
    QVERIFY(!url->isEnabled());
    QVERIFY(warnings->text().isEmpty());
    choose(child<QComboBox>(d, "detectorCombo"), "http");
    QVERIFY(url->isEnabled());
    // Not something a run can use yet: said, not refused.
    QVERIFY(!warnings->text().isEmpty());
    QVERIFY(d.okButton()->isEnabled());
    url->setText(QStringLiteral("not a url"));
    QVERIFY(url->property("invalid").toBool());
    QVERIFY(!d.okButton()->isEnabled());
  }

  void plannerOptionsFollowThePlanner() {
    SettingsDialog& d = *dialog_;
    auto* planner = child<QComboBox>(d, "plannerCombo");
    choose(child<QComboBox>(d, "plannerOption_heuristic"), "ff");
    choose(planner, "gbfs");
    // gbfs has preferred operators too; the heuristic chosen for A* carries over.
    QCOMPARE(child<QComboBox>(d, "plannerOption_heuristic")->currentText(), QStringLiteral("ff"));
    QVERIFY(d.findChild<QComboBox*>(QStringLiteral("plannerOption_preferred-operators")) != nullptr);
    QCOMPARE(d.settings().parts.planner, std::string("gbfs"));
    QCOMPARE(d.settings().parts.planner_options.at("heuristic"), std::string("ff"));

    choose(planner, "fast-downward");
    QVERIFY(d.findChild<QComboBox*>(QStringLiteral("plannerOption_heuristic")) == nullptr);
    auto* alias = child<QLineEdit>(d, "plannerOption_alias");
    QVERIFY(alias->text().isEmpty());  // the default applies; it is the placeholder
    QVERIFY(alias->placeholderText().contains(QStringLiteral("seq-opt-fdss-1")));
    alias->setText(QStringLiteral("lama-first"));
    QCOMPARE(d.settings().parts.planner_options, (nesy::planner::PlannerOptions{{"alias", "lama-first"}}));
  }

  void aMalformedControllerAddressIsFlaggedAndOkIsDisabled() {
    SettingsDialog& d = *dialog_;
    auto* left = child<QLineEdit>(d, "leftControllerEdit");
    auto* right = child<QLineEdit>(d, "rightControllerEdit");
    QVERIFY(!left->isEnabled());  // the simulator needs no controllers
    choose(child<QComboBox>(d, "executorCombo"), "ur");
    QVERIFY(left->isEnabled() && right->isEnabled());
    left->setText(QStringLiteral("10.0.0.x:30002"));
    right->setText(QStringLiteral("ur-right.cell.local:30002"));
    QVERIFY(left->property("invalid").toBool());
    QVERIFY(!right->property("invalid").toBool());
    QVERIFY(left->toolTip().contains(QStringLiteral("10.0.0.x:30002")));
    QVERIFY(!d.okButton()->isEnabled());
    QCOMPARE(d.problems().size(), 1);
    QVERIFY(d.problems().front().contains(QStringLiteral("10.0.0.x:30002")));
    // OK does nothing meanwhile: nothing is saved.
    d.accept();
    QCOMPARE(d.result(), int(QDialog::Rejected));
    QVERIFY(!store_->contains(QStringLiteral("execution/executor")));

    left->setText(QStringLiteral("10.0.0.5:70000"));  // no such port
    QVERIFY(left->property("invalid").toBool());
    left->setText(QStringLiteral("10.0.0.5:30002"));
    QVERIFY(!left->property("invalid").toBool());
    QVERIFY2(d.okButton()->isEnabled(), qPrintable(d.problems().join('\n')));
    // Empty is the scene file's address for the arm: no problem, OK stays enabled.
    right->clear();
    QVERIFY(!right->property("invalid").toBool());
    QVERIFY2(d.okButton()->isEnabled(), qPrintable(d.problems().join('\n')));
    QVERIFY(right->placeholderText().contains(QStringLiteral("scene file")));
    QVERIFY(right->toolTip().contains(QStringLiteral("host:script_port:rtde_port")));
    QVERIFY(right->toolTip().contains(QStringLiteral("scene file")));
  }

  // Both ports, as a test against simulated controllers on ephemeral ports gives them.
  void anRtdePortIsAcceptedAndCheckedToo() {
    SettingsDialog& d = *dialog_;
    choose(child<QComboBox>(d, "executorCombo"), "ur");
    auto* left = child<QLineEdit>(d, "leftControllerEdit");
    left->setText(QStringLiteral("127.0.0.1:41000:41001"));
    QVERIFY(!left->property("invalid").toBool());
    QVERIFY2(d.okButton()->isEnabled(), qPrintable(d.problems().join('\n')));
    QCOMPARE(d.settings().parts.left_controller, std::string("127.0.0.1:41000:41001"));
    left->setText(QStringLiteral("127.0.0.1:41000:70000"));  // no such RTDE port
    QVERIFY(left->property("invalid").toBool());
    QVERIFY(!d.okButton()->isEnabled());
    QCOMPARE(d.problems().size(), 1);
    QVERIFY2(d.problems().front().contains(QStringLiteral("RTDE port '70000'")), qPrintable(d.problems().front()));
    QVERIFY(left->toolTip().contains(QStringLiteral("RTDE port '70000'")));
  }

  void aBadCameraSizeIsFlagged() {
    SettingsDialog& d = *dialog_;
    auto* camera = child<QComboBox>(d, "cameraCombo");
    camera->setCurrentText(QStringLiteral("1280x"));
    QVERIFY(camera->property("invalid").toBool());
    QVERIFY(!d.okButton()->isEnabled());
    camera->setCurrentText(QStringLiteral("640x360"));
    QVERIFY(d.okButton()->isEnabled());
    QCOMPARE(d.settings().parts.camera, std::string("640x360"));
  }

  void acceptSavesWhatLoadsBackEqual() {
    SettingsDialog& d = *dialog_;
    choose(child<QComboBox>(d, "backendCombo"), "http");
    child<QLineEdit>(d, "baseUrlEdit")->setText(QStringLiteral("http://127.0.0.1:8080/v1"));
    child<QLineEdit>(d, "modelEdit")->setText(QStringLiteral("llama-3"));
    child<QLineEdit>(d, "apiKeyEnvEdit")->setText(QStringLiteral("LOCAL_KEY"));
    child<QLineEdit>(d, "recordEdit")->setText(dir_.filePath(QStringLiteral("rec.cassette.json")));
    choose(child<QComboBox>(d, "plannerCombo"), "lazy-gbfs");
    choose(child<QComboBox>(d, "plannerOption_preferred-operators"), "false");
    child<QDoubleSpinBox>(d, "timeLimitSpin")->setValue(12.5);
    child<QSpinBox>(d, "maxReplansSpin")->setValue(2);
    child<QCheckBox>(d, "fallbackCheck")->setChecked(true);
    child<QCheckBox>(d, "closedLoopCheck")->setChecked(false);
    choose(child<QComboBox>(d, "detectorCombo"), "http");
    child<QLineEdit>(d, "detectorUrlEdit")->setText(QStringLiteral("http://127.0.0.1:8000/detect"));
    child<QComboBox>(d, "cameraCombo")->setCurrentText(QStringLiteral("848x480"));
    choose(child<QComboBox>(d, "executorCombo"), "ur");
    child<QLineEdit>(d, "leftControllerEdit")->setText(QStringLiteral("192.168.1.10:30002"));
    child<QLineEdit>(d, "rightControllerEdit")->setText(QStringLiteral("[fe80::1]:30002"));
    choose(child<QComboBox>(d, "languageCombo"), "ko");
    const OperatorSettings chosen = d.settings();
    QCOMPARE(chosen.parts.model, std::optional<std::string>("llama-3"));
    QCOMPARE(chosen.parts.planner_options.at("preferred-operators"), std::string("false"));

    QVERIFY2(d.okButton()->isEnabled(), qPrintable(d.problems().join('\n')));
    QTest::mouseClick(d.okButton(), Qt::LeftButton);
    QCOMPARE(d.result(), int(QDialog::Accepted));

    QSettings reread(iniPath(), QSettings::IniFormat);
    OperatorSettings loaded;
    loaded.load(reread);
    QCOMPARE(loaded, chosen);
    QCOMPARE(loaded.locale().language(), QLocale::Korean);
    // A new dialog over the same file shows the same.
    QSettings again(iniPath(), QSettings::IniFormat);
    SettingsDialog second(again);
    QCOMPARE(second.settings(), chosen);
  }

  void loadingKeepsOnlyWhatTheRegistriesOffer() {
    store_->setValue(QStringLiteral("llm/backend"), QStringLiteral("gpt"));
    store_->setValue(QStringLiteral("planner/name"), QStringLiteral("dijkstra"));
    store_->setValue(QStringLiteral("pipeline/maxReplans"), QStringLiteral("many"));
    store_->setValue(QStringLiteral("interface/language"), QStringLiteral("tlh"));
    store_->setValue(QStringLiteral("planner/options/astar/heuristic"), QStringLiteral("magic"));
    OperatorSettings loaded;
    loaded.load(*store_);
    const nesy::pipeline::PartsSpec defaults;
    QCOMPARE(loaded.parts.llm, defaults.llm);
    QCOMPARE(loaded.parts.planner, defaults.planner);
    QCOMPARE(loaded.parts.replanning, defaults.replanning);
    QVERIFY(loaded.language.isEmpty());
    QVERIFY(loaded.parts.planner_options.empty());  // "magic" is no heuristic: astar's default applies
  }

  void theKeyIsNeverWritten() {
    const QByteArray secret = "sk-test-0123456789-do-not-store";
    qputenv(kKeyVariable, secret);
    SettingsDialog& d = *dialog_;
    choose(child<QComboBox>(d, "backendCombo"), "http");
    auto* keyEnv = child<QLineEdit>(d, "apiKeyEnvEdit");
    auto* status = child<QLabel>(d, "apiKeyStatusLabel");
    keyEnv->setText(QString::fromLatin1(kKeyVariable));
    QCOMPARE(status->text(), SettingsDialog::tr("set in this environment"));
    QVERIFY(!status->text().contains(QString::fromLatin1(secret)));
    keyEnv->setText(QStringLiteral("NESY_TST_GUI_SETTINGS_UNSET"));
    QCOMPARE(status->text(), SettingsDialog::tr("not set in this environment"));
    keyEnv->setText(QString::fromLatin1(kKeyVariable));
    keyEnv->setText(QStringLiteral("NOT A NAME"));
    QVERIFY(keyEnv->property("invalid").toBool());
    keyEnv->setText(QString::fromLatin1(kKeyVariable));
    QVERIFY(!keyEnv->property("invalid").toBool());

    d.accept();
    QCOMPARE(d.result(), int(QDialog::Accepted));
    QFile file(iniPath());
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    QVERIFY2(bytes.contains(kKeyVariable), bytes.constData());
    QVERIFY2(!bytes.contains(secret), bytes.constData());
    QVERIFY(!bytes.contains("sk-test"));

    // The builder reads the variable's presence, and keeps no value either.
    const nesy::pipeline::BuiltParts built = nesy::pipeline::build_pipeline_parts(d.settings().parts);
    QVERIFY2(built.ok(), built.error.located().c_str());
    QVERIFY(built.api_key_set);
    QCOMPARE(built.input.recorded.llm_api_key_env, std::string(kKeyVariable));
    QCOMPARE(built.backend.http.api_key_env, std::string(kKeyVariable));
  }

  void whatTheDialogSaysBuildsAPipeline() {
    SettingsDialog& d = *dialog_;
    nesy::pipeline::BuiltParts sim = nesy::pipeline::build_pipeline_parts(d.settings().parts);
    QVERIFY2(sim.ok(), sim.error.located().c_str());
    QVERIFY(sim.input.llm != nullptr && sim.input.robot != nullptr);
    QCOMPARE(sim.input.recorded.llm_backend, std::string("sim"));
    QCOMPARE(sim.input.recorded.planner, std::string("astar-lmcut"));
    QCOMPARE(sim.input.settings.planner, std::string("astar"));

    choose(child<QComboBox>(d, "backendCombo"), "replay");
    const QString missing = dir_.filePath(QStringLiteral("missing.cassette.json"));
    child<QLineEdit>(d, "cassetteEdit")->setText(missing);
    QVERIFY(d.okButton()->isEnabled());  // files are the builder's to read
    const nesy::pipeline::BuiltParts replay = nesy::pipeline::build_pipeline_parts(d.settings().parts);
    QVERIFY(!replay.ok());
    QCOMPARE(replay.error.field, std::string("cassette"));
    QVERIFY2(replay.error.message.find(missing.toStdString()) != std::string::npos, replay.error.message.c_str());
    QVERIFY(replay.input.llm == nullptr);
  }
};

QTEST_MAIN(TstGuiSettings)
#include "tst_gui_settings.moc"
