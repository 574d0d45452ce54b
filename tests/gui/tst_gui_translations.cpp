// The Korean translation is complete against the sources, not only against the file: lupdate
// runs over the source folders into a temporary copy of translations/nesyplan_ko.ts, and every
// tr()/translate() string without Korean is listed. Then the compiled translation and Qt's are
// loaded and the operator window and the Settings… dialog are walked for visible text still in
// English (actions, menus, docks, tabs, buttons, labels, group boxes, headers, tooltips,
// placeholders, combo items, spin box suffixes, 3D labels). tst_gui_korean_walk walks a whole
// demonstration and its dialogs the same way.
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include "gui/gui_fixture.h"
#include "support/ui_text_walk.h"
#include "widgets/main_window.h"
#include "widgets/settings_dialog.h"
#include "widgets/translation.h"
#include "widgets/views/scene_geometry.h"
#include "widgets/views/scene_view_3d.h"

namespace {

// ---------------------------------------------------------------- the .ts against the sources

struct TsMessage {
  QString context;
  QString source;
  QString type;              // "unfinished", "vanished", "obsolete" or empty (finished)
  QStringList translations;  // one, or one per numerus form
  bool numerus = false;
};

// Every message of a .ts file's text.
QList<TsMessage> parseTs(const QByteArray& ts, QString* error) {
  QList<TsMessage> out;
  QXmlStreamReader xml(ts);
  QString context;
  TsMessage message;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      if (xml.name() == QLatin1String("name")) {
        context = xml.readElementText();
      } else if (xml.name() == QLatin1String("message")) {
        message =
            TsMessage{context, {}, {}, {}, xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes")};
      } else if (xml.name() == QLatin1String("source")) {
        message.source = xml.readElementText();
      } else if (xml.name() == QLatin1String("translation")) {
        message.type = xml.attributes().value(QLatin1String("type")).toString();
        if (!message.numerus) message.translations << xml.readElementText();
      } else if (xml.name() == QLatin1String("numerusform")) {
        message.translations << xml.readElementText();
      }
    } else if (xml.isEndElement() && xml.name() == QLatin1String("message")) {
      out << message;
    }
  }
  if (xml.hasError()) *error = xml.errorString();
  return out;
}

QStringList placeholders(const QString& s, bool numerus) {
  static const QRegularExpression kArg(QStringLiteral("%(\\d+|n)"));
  QStringList out;
  for (const QRegularExpressionMatch& m : kArg.globalMatch(s)) {
    if (m.captured(1) != QLatin1String("n") || numerus) out << m.captured(0);
  }
  out.sort();
  out.removeDuplicates();
  return out;
}

int mnemonics(const QString& s) {
  QString t = s;
  t.remove(QStringLiteral("&&"));  // a literal ampersand
  static const QRegularExpression kMnemonic(QStringLiteral("&[^\\s&]"));
  return static_cast<int>(t.count(kMnemonic));
}

// What is wrong with one message's Korean; empty when nothing is.
QString problemOf(const TsMessage& m) {
  if (m.type == QLatin1String("unfinished")) return QStringLiteral("unfinished");
  if (!m.type.isEmpty()) return m.type;  // vanished/obsolete: lupdate ran without -no-obsolete
  if (m.translations.isEmpty()) return QStringLiteral("no translation");
  for (const QString& ko : m.translations) {
    if (ko.trimmed().isEmpty()) return QStringLiteral("empty");
    if (placeholders(ko, m.numerus) != placeholders(m.source, m.numerus))
      return QStringLiteral("placeholders differ: ") + ko;
    if (mnemonics(m.source) != mnemonics(ko)) return QStringLiteral("mnemonic differs: ") + ko;
    if (m.source.count(QLatin1Char('\n')) != ko.count(QLatin1Char('\n')))
      return QStringLiteral("line breaks differ: ") + ko;
  }
  return {};
}

QStringList problems(const QList<TsMessage>& messages) {
  QStringList out;
  for (const TsMessage& m : messages) {
    if (const QString p = problemOf(m); !p.isEmpty())
      out << m.context + QStringLiteral(" | ") + m.source + QStringLiteral(" → ") + p;
  }
  return out;
}

// ---------------------------------------------------------------- visible text in the window

using nesy::test::Shown;
using nesy::test::visibleStrings;

// English left in what the window shows: a Latin-letter word that is neither a name (PDDL,
// LLM, NeSyPlan, fps, …) nor data (a URL, a path, a file pattern, a size); Hangul around it
// does not excuse it ("formulate 단계 실패:"). The list and the rules: support/ui_text_walk.h.
// The shipped domain's name is data (the domain dock's summary names it).
bool untranslated(const QString& shown) {
  static const nesy::test::DataNames data{{QStringLiteral("blocksworld")}, {}};
  return !nesy::test::englishWords(shown, data).isEmpty();
}

QStringList untranslatedIn(const QList<Shown>& shown) {
  QStringList out;
  for (const Shown& s : shown) {
    if (untranslated(s.text)) out << s.where + QStringLiteral(": ") + s.text;
  }
  out.removeDuplicates();
  return out;
}

// The offscreen platform warns once per shown top-level window that it cannot propagate size
// hints; that is the platform, not the code under test.
}  // namespace

class TestTranslations : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    nesy::test::GuiSuite suite;
    suite.locale.reset();  // the machine's: only the translation below is Korean
    suite.application = QStringLiteral("tst_gui_translations");
    suite.robot_model = false;
    nesy::test::init_gui_suite(suite);
    // The .qm compiled into nesyplan_widgets, loaded the way nesyplan-operator --lang ko does,
    // and Qt's (qtbase_ko.qm, qt6-translations-l10n): the dialogs' standard buttons are walked too.
    const QString missing = korean_.load();
    QVERIFY2(missing.isEmpty(), qPrintable(missing));
    QVERIFY(korean_.install());
  }

  void cleanupTestCase() { korean_.remove(); }

  // The checks themselves catch what they are for (else they could pass on anything).
  void checksFlagWhatTheyShould() {
    QVERIFY(untranslated(QStringLiteral("Open Session")));
    QVERIFY(untranslated(QStringLiteral("Diff (+3 −1)")));
    QVERIFY(untranslated(QStringLiteral("LLM backend")));
    QVERIFY(untranslated(QStringLiteral("formulate 단계 실패:")));  // Hangul does not excuse a word
    QVERIFY(!untranslated(QStringLiteral("세션 열기(&O)…")));
    QVERIFY(!untranslated(QStringLiteral("문제 PDDL")));
    QVERIFY(!untranslated(QStringLiteral("LLM: %1")));
    QVERIFY(untranslated(QStringLiteral("NeSyPlan sessions (*.nesy)")));
    QVERIFY(!untranslated(QStringLiteral("NeSyPlan (*.nesy)")));
    QVERIFY(!untranslated(QStringLiteral("30 fps")));
    QVERIFY(!untranslated(QStringLiteral("1280x720")));
    QVERIFY(!untranslated(QStringLiteral("LLM(&L)")));
    QVERIFY(untranslated(QStringLiteral("&Quit")));
    QVERIFY(!untranslated(QStringLiteral("/usr/share/nesyplan/domains/blocksworld.pddl")));
    QVERIFY(!untranslated(QString()));

    QString error;
    const QList<TsMessage> sample = parseTs(QByteArrayLiteral(R"(<?xml version="1.0" encoding="utf-8"?>
<TS version="2.1" language="ko_KR" sourcelanguage="en"><context><name>C</name>
<message><source>Done</source><translation>완료</translation></message>
<message><source>Open</source><translation type="unfinished"></translation></message>
<message><source>Seed</source><translation></translation></message>
<message><source>%1 of %2</source><translation>%1</translation></message>
<message><source>&amp;Quit</source><translation>종료</translation></message>
<message numerus="yes"><source>%n error(s)</source><translation><numerusform></numerusform></translation></message>
<message numerus="yes"><source>%n file(s)</source><translation><numerusform>파일 %n개</numerusform></translation></message>
</context></TS>)"),
                                            &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QCOMPARE(sample.size(), 7);
    const QStringList found = problems(sample);
    QCOMPARE(found.size(), 5);
    for (const char* source : {"Open", "Seed", "%1 of %2", "&Quit", "%n error(s)"})
      QVERIFY2(found.filter(QStringLiteral("| %1 →").arg(QLatin1String(source))).size() == 1, source);
  }

  // Without the translation the same walk finds the English window's strings: it sees what the
  // operator sees, menus, docks, tabs, headers and tooltips included.
  void walkFindsEnglishWithoutTheTranslation() {
    QCoreApplication::removeTranslator(&korean_.ours());
    QStringList english;
    {
      nesy::widgets::MainWindow window;
      english = untranslatedIn(visibleStrings(&window));
    }
    QVERIFY(QCoreApplication::installTranslator(&korean_.ours()));
    for (const char* text : {"Describe", "&File", "Camera", "Severity", "Play the dry run (Space)", "Ca&ptured"})
      QVERIFY2(english.filter(QStringLiteral(": ") + QLatin1String(text)).size() >= 1, text);
  }

  // lupdate over the source folders, with the options of widgets/CMakeLists.txt's
  // qt_add_translations, into a copy of the .ts: a tr() string added to the code and not yet
  // translated (or not yet in the file at all) shows up as unfinished.
  void everySourceStringHasKorean() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString ts = dir.filePath(QStringLiteral("nesyplan_ko.ts"));
    QVERIFY(QFile::copy(QStringLiteral(NESY_SOURCE_DIR "/translations/nesyplan_ko.ts"), ts));
    QVERIFY(QFile::setPermissions(ts, QFile::ReadOwner | QFile::WriteOwner));
    QProcess lupdate;
    lupdate.setProcessChannelMode(QProcess::MergedChannels);
    const QString source = QStringLiteral(NESY_SOURCE_DIR);
    // The folders whose code has tr()/QCoreApplication::translate calls; -I resolves their
    // "widgets/..." includes, so each class's tr() gets its namespaced context.
    lupdate.start(
        QStringLiteral(NESY_LUPDATE_PATH),
        {QStringLiteral("-locations"), QStringLiteral("none"), QStringLiteral("-no-obsolete"),
         QStringLiteral("-source-language"), QStringLiteral("en"), QStringLiteral("-I"), source,
         source + QStringLiteral("/widgets"), source + QStringLiteral("/app/operator"), QStringLiteral("-ts"), ts});
    QVERIFY2(lupdate.waitForFinished(120000), NESY_LUPDATE_PATH);
    const QString log = QString::fromLocal8Bit(lupdate.readAll());
    QVERIFY2(lupdate.exitStatus() == QProcess::NormalExit && lupdate.exitCode() == 0, qPrintable(log));

    QFile file(ts);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QString error;
    const QList<TsMessage> messages = parseTs(file.readAll(), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY2(messages.size() > 300, qPrintable(log));  // lupdate did scan the sources
    QSet<QString> contexts;
    for (const TsMessage& m : messages) contexts.insert(m.context);
    QVERIFY(contexts.contains(QStringLiteral("nesy::widgets::MainWindow")));
    QVERIFY(contexts.contains(QStringLiteral("nesy::widgets::SettingsDialog")));
    QVERIFY(contexts.contains(QStringLiteral("nesyplan-operator")));  // app/operator's translate() calls
    const QStringList missing = problems(messages);
    if (!missing.isEmpty()) qWarning().noquote() << "Without Korean:\n  " + missing.join(QStringLiteral("\n  "));
    QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("%1 of %2 messages lack Korean (listed above); translate "
                                                          "them in translations/nesyplan_ko.ts after `cmake --build "
                                                          "<dir> --target update_translations`")
                                               .arg(missing.size())
                                               .arg(messages.size())));
  }

  void mainWindowShowsNoEnglish() {
    nesy::widgets::MainWindow window;
    window.resize(1600, 1000);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCoreApplication::processEvents();
    QList<Shown> shown = visibleStrings(&window, kWithQtStrings);
    for (const nesy::widgets::SceneLabel& label : window.sceneView()->frame().labels)
      shown << Shown{QStringLiteral("sceneView label"), label.text};
    QVERIFY(shown.size() > 200);
    // The walk does see the window's text (it is not walking an empty tree).
    bool sawDescribe = false;
    for (const Shown& s : shown) sawDescribe = sawDescribe || s.text == QStringLiteral("설명");
    QVERIFY(sawDescribe);
    const QStringList english = untranslatedIn(shown);
    QVERIFY2(english.isEmpty(), qPrintable(QStringLiteral("\n  ") + english.join(QStringLiteral("\n  "))));
  }

  void settingsDialogShowsNoEnglish() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QSettings store(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    nesy::widgets::SettingsDialog dialog(store);
    const QList<Shown> shown = visibleStrings(&dialog, kWithQtStrings);
    QVERIFY(shown.size() > 100);
    QCOMPARE(dialog.windowTitle(), QStringLiteral("설정"));
    const QStringList english = untranslatedIn(shown);
    QVERIFY2(english.isEmpty(), qPrintable(QStringLiteral("\n  ") + english.join(QStringLiteral("\n  "))));
  }

 private:
  // Qt's own widgets and standard buttons too: Qt's Korean is loaded.
  static constexpr nesy::test::WalkOptions kWithQtStrings{true, false};
  nesy::test::KoreanTranslations korean_;
};

QTEST_MAIN(TestTranslations)
#include "tst_gui_translations.moc"
