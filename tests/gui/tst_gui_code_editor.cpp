// The code editors of the operator window (docs/operator-window.md): PDDL and program highlighting,
// diagnostic underlines at the exact range with hover text, jump-to-line, the live check
// while typing (debounced, off the UI thread, stale results dropped), the version diff, and
// the diagnostics list's jump signal.
#include <QApplication>
#include <QFile>
#include <QHelpEvent>
#include <QLabel>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>
#include <QTextBlock>
#include <QTextLayout>
#include <QToolTip>
#include <QTreeWidget>

#include "widgets/docks/diagnostics_dock.h"
#include "widgets/docks/domain_dock.h"
#include "widgets/docks/problem_pddl_dock.h"
#include "widgets/docks/program_dock.h"
#include "widgets/pddl_live_checker.h"
#include "widgets/views/code_editor.h"
#include "widgets/views/pddl_highlighter.h"
#include "widgets/views/program_highlighter.h"
#include "widgets/views/text_diff_view.h"

using nesy::widgets::CodeEditor;
using nesy::widgets::DiagnosticsDock;
using nesy::widgets::PddlHighlighter;
using nesy::widgets::PddlLiveChecker;
using nesy::widgets::ProblemPddlDock;
using nesy::widgets::ProgramDock;
using nesy::widgets::ProgramHighlighter;
using nesy::widgets::TextDiffView;

namespace {

QString readFile(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return {};
  return QString::fromUtf8(f.readAll());
}

QString stackProblem() {
  return readFile(QStringLiteral(NESY_RESOURCE_DIR "/domains/examples/stack.pddl"));
}
QString blocksworld() {
  return readFile(QStringLiteral(NESY_RESOURCE_DIR "/domains/blocksworld.pddl"));
}

// The highlighter's format at `column` (0-based) of `line` (1-based); an invalid format when
// the character has none.
QTextCharFormat formatAt(const QTextDocument* doc, int line, int column) {
  const QTextBlock block = doc->findBlockByNumber(line - 1);
  for (const QTextLayout::FormatRange& r : block.layout()->formats())
    if (column >= r.start && column < r.start + r.length) return r.format;
  return {};
}

bool sameColor(const QTextCharFormat& a, const QTextCharFormat& b) {
  return a.foreground().color() == b.foreground().color() && a.hasProperty(QTextFormat::ForegroundBrush);
}

QString blockText(const QTextDocument* doc, int line) {
  return doc->findBlockByNumber(line - 1).text();
}

void settle(QWidget& w) {
  w.resize(700, 500);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
}

}  // namespace

class TestCodeEditor : public QObject {
  Q_OBJECT

 private slots:
  void pddlHighlighterFormatsKeywordsCommentsVariablesAndTypes() {
    CodeEditor editor;
    auto* highlighter = new PddlHighlighter(editor.document());
    editor.setPlainText(
        QStringLiteral("; a comment (with parens)\n"
                       "(define (problem p1)\n"
                       "  (:objects red green - block t1 - table)\n"
                       "  (:init (on red green) (= (cost) 3))\n"
                       "  (:goal (and (not (holding ?x)))))"));
    const QTextDocument* doc = editor.document();
    const QTextCharFormat keyword = highlighter->format(PddlHighlighter::Keyword);
    const QTextCharFormat comment = highlighter->format(PddlHighlighter::Comment);
    QVERIFY(keyword.foreground().color() != comment.foreground().color());
    // The whole first line is comment, parentheses included.
    QVERIFY(sameColor(formatAt(doc, 1, 0), comment));
    QVERIFY(sameColor(formatAt(doc, 1, 24), comment));
    QVERIFY(formatAt(doc, 1, 24).fontItalic());
    // "(define (problem p1)": define at 1..6, problem at 9..15; p1 is a plain name.
    QVERIFY(sameColor(formatAt(doc, 2, 1), keyword));
    QVERIFY(sameColor(formatAt(doc, 2, 6), keyword));
    QVERIFY(!sameColor(formatAt(doc, 2, 7), keyword));  // the space
    QVERIFY(sameColor(formatAt(doc, 2, 9), keyword));
    QVERIFY(!formatAt(doc, 2, 17).hasProperty(QTextFormat::ForegroundBrush));  // "p1"
    // ":objects", and the type names after " - ", not the objects before it.
    QVERIFY(sameColor(formatAt(doc, 3, 3), keyword));
    const QTextCharFormat type = highlighter->format(PddlHighlighter::Type);
    QVERIFY(sameColor(formatAt(doc, 3, blockText(doc, 3).indexOf("block")), type));
    QVERIFY(sameColor(formatAt(doc, 3, blockText(doc, 3).indexOf("table")), type));
    QVERIFY(!formatAt(doc, 3, blockText(doc, 3).indexOf("red")).hasProperty(QTextFormat::ForegroundBrush));
    // "=" after "(", a number, "and"/"not" and a ?variable.
    QVERIFY(sameColor(formatAt(doc, 4, blockText(doc, 4).indexOf("=")), keyword));
    QVERIFY(sameColor(formatAt(doc, 4, blockText(doc, 4).indexOf("3")), highlighter->format(PddlHighlighter::Number)));
    QVERIFY(!formatAt(doc, 4, blockText(doc, 4).indexOf("on ")).hasProperty(QTextFormat::ForegroundBrush));
    QVERIFY(sameColor(formatAt(doc, 5, blockText(doc, 5).indexOf("and")), keyword));
    QVERIFY(sameColor(formatAt(doc, 5, blockText(doc, 5).indexOf("not")), keyword));
    QVERIFY(sameColor(formatAt(doc, 5, blockText(doc, 5).indexOf("?x") + 1),
                      highlighter->format(PddlHighlighter::Variable)));
    // Parentheses by depth, carried across lines: "(:goal" is at depth 1, "(and" at 2.
    QVERIFY(sameColor(formatAt(doc, 5, 2), highlighter->parenFormat(1)));
    QVERIFY(sameColor(formatAt(doc, 5, blockText(doc, 5).indexOf("(and")), highlighter->parenFormat(2)));
  }

  void programHighlighterFormatsKeywordsStringsCommentsAndPrimitives() {
    CodeEditor editor;
    auto* highlighter = new ProgramHighlighter(editor.document());
    QVERIFY(highlighter->primitives().contains(QStringLiteral("pick_up_object")));  // from core's rw_primitives()
    editor.setPlainText(
        QStringLiteral("def move(label):\n"
                       "    pose = rw.get_grasp_pose(label, None)  # where to grasp\n"
                       "    print('not # a comment', 42)\n"
                       "    s = \"\"\"two\n"
                       "lines\"\"\" if True else pick_up_object\n"));
    const QTextDocument* doc = editor.document();
    const QTextCharFormat keyword = highlighter->format(ProgramHighlighter::Keyword);
    const QTextCharFormat string = highlighter->format(ProgramHighlighter::String);
    const QTextCharFormat comment = highlighter->format(ProgramHighlighter::Comment);
    QVERIFY(sameColor(formatAt(doc, 1, 0), keyword));                         // def
    QVERIFY(!formatAt(doc, 1, 4).hasProperty(QTextFormat::ForegroundBrush));  // move
    QVERIFY(sameColor(formatAt(doc, 2, blockText(doc, 2).indexOf("get_grasp_pose")),
                      highlighter->format(ProgramHighlighter::Primitive)));
    QVERIFY(sameColor(formatAt(doc, 2, blockText(doc, 2).indexOf("None")), keyword));
    QVERIFY(sameColor(formatAt(doc, 2, blockText(doc, 2).indexOf("#")), comment));
    QVERIFY(sameColor(formatAt(doc, 2, blockText(doc, 2).size() - 1), comment));
    QVERIFY(sameColor(formatAt(doc, 3, 4), highlighter->format(ProgramHighlighter::Builtin)));  // print(
    // A '#' inside a string is the string's.
    QVERIFY(sameColor(formatAt(doc, 3, blockText(doc, 3).indexOf("#")), string));
    QVERIFY(
        sameColor(formatAt(doc, 3, blockText(doc, 3).indexOf("42")), highlighter->format(ProgramHighlighter::Number)));
    // A triple-quoted string continues on the next line, and ends there.
    QVERIFY(sameColor(formatAt(doc, 4, blockText(doc, 4).indexOf("two")), string));
    QVERIFY(sameColor(formatAt(doc, 5, 0), string));
    QVERIFY(sameColor(formatAt(doc, 5, blockText(doc, 5).indexOf("if")), keyword));
    // Not a call: a primitive's name alone is not coloured as a call.
    QVERIFY(!formatAt(doc, 5, blockText(doc, 5).indexOf("pick_up_object")).hasProperty(QTextFormat::ForegroundBrush));
  }

  void marksUnderlineTheExactCharacters() {
    CodeEditor editor;
    QStringList lines;
    for (int i = 1; i <= 10; ++i) lines << QStringLiteral("    (atom%1 arg%1) rest").arg(i);
    editor.setPlainText(lines.join('\n'));
    const QTextDocument* doc = editor.document();
    const int line7 = doc->findBlockByNumber(6).position();
    editor.setMarks({
        // Only a start: the token at 7:5 is "(", one character.
        {.line = 7,
         .column = 5,
         .endLine = 0,
         .endColumn = 0,
         .severity = "error",
         .code = "pddl.syntax.unbalanced",
         .message = "missing ')'",
         .hint = "close it"},
        // A start inside a word: to the end of the word "atom3".
        {.line = 3,
         .column = 6,
         .endLine = 0,
         .endColumn = 0,
         .severity = "warning",
         .code = "w",
         .message = "m",
         .hint = ""},
        // An explicit half-open range over "arg2".
        {.line = 2,
         .column = 12,
         .endLine = 2,
         .endColumn = 16,
         .severity = "error",
         .code = "c",
         .message = "m",
         .hint = ""},
        // Column 0: the whole line.
        {.line = 9,
         .column = 0,
         .endLine = 0,
         .endColumn = 0,
         .severity = "error",
         .code = "c",
         .message = "m",
         .hint = ""},
    });
    const QList<QTextEdit::ExtraSelection>& s = editor.markSelections();
    QCOMPARE(s.size(), 4);
    QCOMPARE(s[0].cursor.selectionStart(), line7 + 4);
    QCOMPARE(s[0].cursor.selectionEnd(), line7 + 5);
    QCOMPARE(s[0].cursor.selectedText(), QStringLiteral("("));
    QCOMPARE(s[0].format.underlineStyle(), QTextCharFormat::WaveUnderline);
    QCOMPARE(s[1].cursor.selectedText(), QStringLiteral("atom3"));
    QCOMPARE(s[2].cursor.selectedText(), QStringLiteral("arg2"));
    QCOMPARE(s[3].cursor.selectedText(), lines[8]);
    // Errors and warnings are told apart by colour.
    QVERIFY(s[0].format.underlineColor() != s[1].format.underlineColor());
    QCOMPARE(s[0].format.underlineColor(), s[2].format.underlineColor());
    // The underlines are in the editor's extra selections.
    int underlined = 0;
    for (const QTextEdit::ExtraSelection& e : editor.extraSelections())
      underlined += e.format.underlineStyle() == QTextCharFormat::WaveUnderline;
    QCOMPARE(underlined, 4);
    editor.clearMarks();
    QVERIFY(editor.markSelections().isEmpty());
    QVERIFY(editor.extraSelections().isEmpty());
  }

  void coreDiagnosticsLandOnTheirCharacters() {
    // A real core finding: the comma in "(on red, green)" at the column core reports.
    QString problem = stackProblem();
    problem.replace(QStringLiteral("(on red green)"), QStringLiteral("(on red, green)"));
    const PddlLiveChecker::Result r =
        PddlLiveChecker::check(blocksworld().toStdString(), "domain.pddl", problem.toStdString());
    QCOMPARE(r.errors, 1);
    QCOMPARE(r.diagnostics.front().code, std::string("pddl.syntax.unexpected-char"));
    CodeEditor editor;
    editor.setPlainText(problem);
    editor.setMarks(r.marks);
    QCOMPARE(editor.markSelections().size(), 1);
    QCOMPARE(editor.markSelections()[0].cursor.selectedText(), QStringLiteral(","));
    QCOMPARE(editor.markSelections()[0].cursor.block().blockNumber() + 1, r.diagnostics.front().line);

    // Core counts bytes: after a two-byte character the QString column is one less.
    const nesy::session::Diagnostic d{.severity = "error",
                                      .code = "c",
                                      .line = 1,
                                      .column = 5,
                                      .end_line = 1,
                                      .end_column = 6,
                                      .message = "m",
                                      .hint = ""};
    const CodeEditor::Mark m = CodeEditor::markFromDiagnostic(d, QStringLiteral("(é x)"));
    QCOMPARE(m.column, 4);
    QCOMPARE(m.endColumn, 5);
  }

  void hoveringAMarkShowsItsMessageAndHint() {
    CodeEditor editor;
    editor.setPlainText(QStringLiteral("(define (problem p)\n  (:init (on red, green)))"));
    editor.setMarks({{.line = 2,
                      .column = 17,
                      .endLine = 2,
                      .endColumn = 18,
                      .severity = "error",
                      .code = "pddl.syntax.unexpected-char",
                      .message = "unexpected ','",
                      .hint = "PDDL separates arguments with spaces"}});
    settle(editor);
    QTextCursor inside = editor.markSelections()[0].cursor;
    inside.setPosition(inside.selectionStart());
    const QPoint at = editor.cursorRect(inside).center() + QPoint(editor.fontMetrics().horizontalAdvance(',') / 2, 0);
    QHelpEvent help(QEvent::ToolTip, at, editor.viewport()->mapToGlobal(at));
    QApplication::sendEvent(editor.viewport(), &help);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().contains(QStringLiteral("unexpected ','")), qPrintable(QToolTip::text()));
    QVERIFY(QToolTip::text().contains(QStringLiteral("PDDL separates arguments with spaces")));
    QVERIFY(QToolTip::text().contains(QStringLiteral("pddl.syntax.unexpected-char")));
    // Elsewhere on the text, and far right of the line's end: no mark.
    QTextCursor start(editor.document());
    QVERIFY(editor.markToolTipAt(editor.cursorRect(start).center()).isEmpty());
    QTextCursor lineEnd(editor.document()->findBlockByNumber(1));
    lineEnd.movePosition(QTextCursor::EndOfBlock);
    QVERIFY(editor.markToolTipAt(editor.cursorRect(lineEnd).center() + QPoint(200, 0)).isEmpty());
  }

  void goToMovesTheCursorAndFocuses() {
    CodeEditor editor;
    QStringList lines;
    for (int i = 1; i <= 300; ++i) lines << QStringLiteral("line %1 text").arg(i);
    editor.setPlainText(lines.join('\n'));
    settle(editor);
    editor.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&editor));
    editor.goTo(200, 6);
    QCOMPARE(editor.textCursor().blockNumber(), 199);
    QCOMPARE(editor.textCursor().positionInBlock(), 5);
    QVERIFY(editor.hasFocus());
    QVERIFY(editor.verticalScrollBar()->value() > 150);  // scrolled there
    // Out of range is clamped, not an error.
    editor.goTo(9999, 9999);
    QCOMPARE(editor.textCursor().blockNumber(), 299);
    QCOMPARE(editor.textCursor().positionInBlock(), lines.last().size());
  }

  void currentAndFailingLinesAreHighlighted() {
    CodeEditor editor;
    editor.setPlainText(QStringLiteral("a\nb\nc\nd"));
    auto fullWidthLines = [&] {
      QList<int> out;
      for (const QTextEdit::ExtraSelection& e : editor.extraSelections())
        if (e.format.boolProperty(QTextFormat::FullWidthSelection)) out << e.cursor.blockNumber() + 1;
      return out;
    };
    editor.setCurrentLine(2);
    QCOMPARE(fullWidthLines(), QList<int>({2}));
    editor.setFailingLine(4);
    QCOMPARE(fullWidthLines(), QList<int>({2, 4}));
    QCOMPARE(editor.failingLine(), 4);
    editor.setCurrentLine(0);
    editor.setFailingLine(0);
    QVERIFY(fullWidthLines().isEmpty());
    QVERIFY(editor.lineNumberAreaWidth() > 0);
  }

  void liveCheckMarksATypedSyntaxErrorAndClearsItWhenFixed() {
    ProblemPddlDock dock;
    settle(dock);
    PddlLiveChecker* checker = dock.liveChecker();
    QCOMPARE(checker->debounceInterval(), 400);  // the default
    checker->setDebounceInterval(30);
    QSignalSpy checked(checker, &PddlLiveChecker::checked);
    QPlainTextEdit* editor = dock.editor();
    editor->setFocus();
    // The stack example with a comma in one :init atom, typed line by line.
    QString problem = stackProblem();
    problem.replace(QStringLiteral("(on red green)"), QStringLiteral("(on red, green)"));
    const QStringList lines = problem.split('\n');
    const int commaLine = int(lines.indexOf(QRegularExpression(QStringLiteral(".*red, green.*")))) + 1;
    for (int i = 0; i < lines.size(); ++i) {
      QTest::keyClicks(editor, lines[i]);
      if (i + 1 < lines.size()) QTest::keyClick(editor, Qt::Key_Return);
    }
    QCOMPARE(editor->toPlainText(), problem);
    QTRY_VERIFY(checked.count() >= 1);
    QCOMPARE(checked.count(), 1);  // one check for the whole burst of typing
    QCOMPARE(checked.last().at(1).toInt(), 1);
    const QList<CodeEditor::Mark>& marks = dock.codeEditor()->marks();
    QCOMPARE(marks.size(), 1);
    QCOMPARE(marks[0].line, commaLine);
    QCOMPARE(marks[0].code, QStringLiteral("pddl.syntax.unexpected-char"));
    QCOMPARE(dock.codeEditor()->markSelections()[0].cursor.selectedText(), QStringLiteral(","));
    QVERIFY(dock.checkStatusLabel()->text().contains(QStringLiteral("1 error")));

    // Fix it by deleting the comma.
    dock.codeEditor()->goTo(marks[0].line, marks[0].column);
    QTest::keyClick(editor, Qt::Key_Delete);
    QTRY_COMPARE(checked.count(), 2);
    QCOMPARE(checked.last().at(1).toInt(), 0);
    QVERIFY(dock.codeEditor()->marks().isEmpty());
    QVERIFY(dock.codeEditor()->markSelections().isEmpty());
    QCOMPARE(dock.checkStatusLabel()->text(), QStringLiteral("No problems found"));
  }

  void staleResultsAreDropped() {
    QPlainTextEdit editor;
    PddlLiveChecker checker(&editor);
    checker.setDomainText(blocksworld());
    checker.setDebounceInterval(20);
    QSignalSpy checked(&checker, &PddlLiveChecker::checked);
    QString broken = stackProblem();
    broken.replace(QStringLiteral("(on red green)"), QStringLiteral("(on red, green)"));
    editor.setPlainText(broken);
    checker.checkNow();  // runs on the broken text …
    QVERIFY(checker.isChecking());
    editor.setPlainText(stackProblem());  // … which is replaced before its result can arrive
    QTRY_COMPARE(checked.count(), 1);
    QCOMPARE(checker.staleResultsDropped(), 1);
    QCOMPARE(checked.first().at(1).toInt(), 0);  // only the clean text's result was delivered
    QVERIFY(checker.lastResult().marks.isEmpty());
    QTRY_VERIFY(!checker.isChecking());

    // Disabled: edits start no check.
    checker.setEnabled(false);
    editor.setPlainText(broken);
    QTest::qWait(80);
    QCOMPARE(checked.count(), 1);
  }

  void diffCountsAddedAndRemovedLines() {
    TextDiffView view;
    view.setTexts(QStringLiteral("a\nb\nc\n"), QStringLiteral("a\nB\nc\nd\n"));
    QCOMPARE(view.addedLines(), 2);
    QCOMPARE(view.removedLines(), 1);
    QCOMPARE(view.toPlainText(), QStringLiteral("  a\n- b\n+ B\n  c\n+ d"));
    QVERIFY(view.isReadOnly());
    const QTextDocument* doc = view.document();
    const QColor removed = doc->findBlockByNumber(1).blockFormat().background().color();
    const QColor added = doc->findBlockByNumber(2).blockFormat().background().color();
    QVERIFY(removed != added);
    QVERIFY(removed.red() > removed.green());
    QVERIFY(added.green() > added.red());
    QCOMPARE(doc->findBlockByNumber(0).blockFormat().background().style(), Qt::NoBrush);

    view.setTexts(QStringLiteral("same\ntext"), QStringLiteral("same\ntext\n"));
    QCOMPARE(view.addedLines(), 0);
    QCOMPARE(view.removedLines(), 0);
    QVERIFY(view.toPlainText().isEmpty());
    QVERIFY(view.placeholderText().contains(QStringLiteral("No changes")));
  }

  void problemDockDiffFollowsTheEditor() {
    ProblemPddlDock dock;
    dock.setPreviousVersion(QStringLiteral("(a)\n(b)\n"));
    dock.editor()->setPlainText(QStringLiteral("(a)\n(b)\n"));
    QVERIFY(!dock.diffView()->hasChanges());
    dock.editor()->setPlainText(QStringLiteral("(a)\n(c)\n(d)\n"));
    QCOMPARE(dock.diffView()->addedLines(), 2);
    QCOMPARE(dock.diffView()->removedLines(), 1);
    QVERIFY(dock.tabs()->tabText(ProblemPddlDock::DiffTab).contains(QStringLiteral("+2")));
    dock.setPreviousVersion(dock.editor()->toPlainText());
    QVERIFY(!dock.diffView()->hasChanges());
  }

  void diagnosticsDockEmitsTheClickedItemsLocation() {
    DiagnosticsDock dock;
    dock.setDiagnostics({
        {.severity = "error",
         .code = "pddl.syntax.unbalanced",
         .line = 7,
         .column = 5,
         .end_line = 7,
         .end_column = 6,
         .message = "extra ')'",
         .hint = "remove this ')'"},
        {.severity = "error",
         .code = "problem.semantic.perception-mismatch",
         .line = 0,
         .column = 0,
         .end_line = 0,
         .end_column = 0,
         .message = "not located",
         .hint = ""},
        {.severity = "warning",
         .code = "w",
         .line = 12,
         .column = 3,
         .end_line = 0,
         .end_column = 0,
         .message = "m",
         .hint = ""},
    });
    QTreeWidget* list = dock.list();
    QCOMPARE(list->topLevelItemCount(), 3);
    QCOMPARE(list->topLevelItem(0)->text(DiagnosticsDock::LocationColumn), QStringLiteral("7:5"));
    QCOMPARE(list->topLevelItem(0)->toolTip(DiagnosticsDock::MessageColumn), QStringLiteral("remove this ')'"));
    QCOMPARE(list->topLevelItem(1)->text(DiagnosticsDock::LocationColumn), QStringLiteral("—"));
    settle(dock);
    QSignalSpy activated(&dock, &DiagnosticsDock::diagnosticActivated);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->topLevelItem(2)).center());
    QCOMPARE(activated.count(), 1);
    QCOMPARE(activated.last().at(0).toInt(), 12);
    QCOMPARE(activated.last().at(1).toInt(), 3);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->topLevelItem(0)).center());
    QCOMPARE(activated.count(), 2);
    QCOMPARE(activated.last().at(0).toInt(), 7);
    QCOMPARE(activated.last().at(1).toInt(), 5);
    // Without a location there is nowhere to jump.
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->topLevelItem(1)).center());
    QCOMPARE(activated.count(), 2);
  }

  void programDockShowsStaticAndEffectChecks() {
    ProgramDock dock;
    settle(dock);
    dock.editor()->setPlainText(QStringLiteral("pose = rw.get_grasp_pose('red', bbox)\nrw.pick_up_object(pose)\n"));
    dock.setStaticCheck({{.line = 1,
                          .column = 33,
                          .endLine = 1,
                          .endColumn = 37,
                          .severity = "error",
                          .code = "code.name",
                          .message = "name 'bbox' is not defined",
                          .hint = "detect it first"}});
    QCOMPARE(dock.staticCheckList()->topLevelItemCount(), 1);
    QVERIFY(dock.staticCheckList()->isVisible());
    QCOMPARE(dock.codeEditor()->markSelections()[0].cursor.selectedText(), QStringLiteral("bbox"));
    QVERIFY(dock.staticCheckLabel()->text().contains(QStringLiteral("1 finding")));
    // Clicking the finding jumps to it.
    QTreeWidget* list = dock.staticCheckList();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->topLevelItem(0)).center());
    QCOMPARE(dock.editor()->textCursor().blockNumber(), 0);
    QCOMPARE(dock.editor()->textCursor().positionInBlock(), 32);

    dock.setEffectCheck(false, QStringLiteral("red ends on t2, the plan says t6"));
    QVERIFY(dock.effectCheckLabel()->text().contains(QStringLiteral("red ends on t2")));
    QCOMPARE(dock.effectCheckLabel()->property("effectOk").toBool(), false);
    dock.setFailingLine(2);
    QCOMPARE(dock.codeEditor()->failingLine(), 2);

    dock.clearResults();
    QVERIFY(!dock.staticCheckList()->isVisible());
    QVERIFY(dock.codeEditor()->marks().isEmpty());
    QCOMPARE(dock.codeEditor()->failingLine(), 0);
    QVERIFY(dock.effectCheckLabel()->text().isEmpty());
  }

  void domainDockIsAHighlightedReadOnlyCodeEditor() {
    nesy::widgets::DomainDock dock;
    QVERIFY(dock.isLoaded());
    QVERIFY(dock.codeEditor()->isReadOnly());
    QVERIFY(dock.codeEditor()->marks().isEmpty());  // the shipped domain reads cleanly
    const QTextDocument* doc = dock.codeEditor()->document();
    int defineLine = 0;
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
      if (b.text().startsWith(QStringLiteral("(define"))) defineLine = b.blockNumber() + 1;
    QVERIFY(defineLine > 0);
    QVERIFY(formatAt(doc, defineLine, 1).fontWeight() == QFont::Bold);  // "define" as a keyword
    QVERIFY(formatAt(doc, 1, 0).fontItalic());                          // the header comment
  }
};

QTEST_MAIN(TestCodeEditor)
#include "tst_gui_code_editor.moc"
