#pragma once
// The text a window shows, collected for the translation suites (tst_gui_translations,
// tst_gui_korean_walk): every widget's own text, tooltips and placeholders, tab bars, group
// boxes, headers, combo items, spin box affixes, every action (menus, submenus, context
// menus and tool buttons place actions), and on request each item view's cells. Then the
// check that a Korean string has no English word left in it.
#include <QAbstractButton>
#include <QAbstractItemModel>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QSpinBox>
#include <QString>
#include <QStringList>
#include <QTabBar>
#include <QTabWidget>
#include <QTableView>
#include <QTextDocumentFragment>
#include <QTextEdit>
#include <QTreeView>
#include <QWidget>

namespace nesy::test {

struct Shown {
  QString where;
  QString text;
  const QObject* owner = nullptr;  // the widget or action that shows it
  int column = -1;                 // an item view's cell: its column
};

inline QString nameOf(const QObject* o) {
  return QString::fromLatin1(o->metaObject()->className()) + QLatin1Char('#') + o->objectName();
}

inline QString plainText(const QString& text) {
  return Qt::mightBeRichText(text) ? QTextDocumentFragment::fromHtml(text).toPlainText() : text;
}

struct WalkOptions {
  // Qt's own widgets ("qt_" names: a message box's labels, a file dialog's parts) and the
  // standard buttons of a button box (OK, Cancel, Save, Discard): Qt's strings, Korean only
  // when qtbase_ko.qm is loaded. The walk in Korean loads it and walks them.
  bool qtStrings = false;
  // Each item view's cells, display text and tooltip (the caller leaves out the columns that
  // show data: PDDL atoms, core's messages).
  bool cells = false;
};

// Widgets whose text is not ours to translate:
//  - Qt's own (see WalkOptions::qtStrings);
//  - core's registry text shown as it is (SettingsDialog): core has no Qt and documents its
//    planners and their options in English; the dialog shows the planner's doc, an option's
//    name and doc, and the chosen provider's quirks verbatim.
inline bool notOurs(const QObject* o, const WalkOptions& options) {
  if (!options.qtStrings) {
    if (o->objectName().startsWith(QLatin1String("qt_"))) return true;
    if (const auto* button = qobject_cast<const QPushButton*>(o)) {
      if (const auto* box = qobject_cast<const QDialogButtonBox*>(button->parent());
          box != nullptr && box->standardButton(const_cast<QPushButton*>(button)) != QDialogButtonBox::NoButton)
        return true;
    }
  }
  if (o->objectName() == QLatin1String("plannerDocLabel") || o->property("plannerOption").isValid()) return true;
  // The provider table's line on what a service refuses or sends (llm::Provider::quirks).
  if (o->objectName() == QLatin1String("providerQuirksLabel")) return true;
  if (const auto* label = qobject_cast<const QLabel*>(o); label != nullptr && label->buddy() != nullptr)
    return label->buddy()->property("plannerOption").isValid();
  return false;
}

inline void addAction(QList<Shown>& out, const QAction* a) {
  if (a->isSeparator()) return;
  const QString n = nameOf(a);
  out << Shown{n + QStringLiteral(" text"), a->text(), a} << Shown{n + QStringLiteral(" iconText"), a->iconText(), a}
      << Shown{n + QStringLiteral(" toolTip"), a->toolTip(), a}
      << Shown{n + QStringLiteral(" statusTip"), a->statusTip(), a};
}

inline void addHeaders(QList<Shown>& out, const QAbstractItemView* view) {
  const QAbstractItemModel* model = view->model();
  if (model == nullptr) return;
  for (int c = 0; c < model->columnCount(); ++c) {
    for (const int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)})
      out << Shown{nameOf(view) + QStringLiteral(" header %1").arg(c),
                   model->headerData(c, Qt::Horizontal, role).toString(), view, c};
  }
}

// Every cell under `parent`, rows' children too (a tree's).
inline void addCells(QList<Shown>& out, const QAbstractItemView* view, const QModelIndex& parent = {}) {
  const QAbstractItemModel* model = view->model();
  if (model == nullptr) return;
  for (int r = 0; r < model->rowCount(parent); ++r) {
    for (int c = 0; c < model->columnCount(parent); ++c) {
      const QModelIndex index = model->index(r, c, parent);
      for (const int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)})
        out << Shown{nameOf(view) + QStringLiteral(" cell %1,%2").arg(r).arg(c), index.data(role).toString(), view, c};
    }
    if (const QModelIndex first = model->index(r, 0, parent); model->hasChildren(first)) addCells(out, view, first);
  }
}

// Whether `w` is part of a `Container` (a combo box's popup list sits in a container of the
// combo box's own).
template <typename Container>
bool insideA(const QWidget* w) {
  for (const QWidget* p = w->parentWidget(); p != nullptr; p = p->parentWidget())
    if (qobject_cast<const Container*>(p) != nullptr) return true;
  return false;
}

// Everything `root` and its children show as text, now or on hover.
inline QList<Shown> visibleStrings(QWidget* root, const WalkOptions& options = {}) {
  QList<Shown> out;
  QSet<const QAction*> actions;
  QList<QWidget*> widgets = root->findChildren<QWidget*>();
  widgets.prepend(root);
  for (QWidget* w : widgets) {
    if (notOurs(w, options)) continue;
    const QString n = nameOf(w);
    if (w->isWindow()) out << Shown{n + QStringLiteral(" windowTitle"), w->windowTitle(), w};
    out << Shown{n + QStringLiteral(" toolTip"), w->toolTip(), w}
        << Shown{n + QStringLiteral(" statusTip"), w->statusTip(), w};
    for (const QAction* a : w->actions()) actions.insert(a);
    if (const auto* dock = qobject_cast<QDockWidget*>(w))
      out << Shown{n + QStringLiteral(" title"), dock->windowTitle(), w};
    if (const auto* menu = qobject_cast<QMenu*>(w)) out << Shown{n + QStringLiteral(" title"), menu->title(), w};
    if (const auto* tabs = qobject_cast<QTabWidget*>(w)) {
      for (int i = 0; i < tabs->count(); ++i)
        out << Shown{n + QStringLiteral(" tab %1").arg(i), tabs->tabText(i), w}
            << Shown{n + QStringLiteral(" tabToolTip %1").arg(i), tabs->tabToolTip(i), w};
    }
    // The main window's tabbed docks: their tabs are a QTabBar of their own.
    if (const auto* bar = qobject_cast<QTabBar*>(w)) {
      for (int i = 0; i < bar->count(); ++i)
        out << Shown{n + QStringLiteral(" tab %1").arg(i), bar->tabText(i), w}
            << Shown{n + QStringLiteral(" tabToolTip %1").arg(i), bar->tabToolTip(i), w};
    }
    if (const auto* button = qobject_cast<QAbstractButton*>(w))
      out << Shown{n + QStringLiteral(" text"), button->text(), w};
    if (const auto* label = qobject_cast<QLabel*>(w))
      out << Shown{n + QStringLiteral(" text"), plainText(label->text()), w};
    if (const auto* group = qobject_cast<QGroupBox*>(w)) out << Shown{n + QStringLiteral(" title"), group->title(), w};
    if (const auto* tree = qobject_cast<QTreeView*>(w)) addHeaders(out, tree);
    if (const auto* table = qobject_cast<QTableView*>(w)) addHeaders(out, table);
    if (const auto* view = qobject_cast<QAbstractItemView*>(w); view != nullptr && options.cells) {
      // A combo box's popup list repeats its items (walked below); a header, its headers; a
      // file dialog's lists are the file system's (names, sizes, dates in the system's
      // locale), not the interface's.
      if (!insideA<QComboBox>(view) && !insideA<QFileDialog>(view) && qobject_cast<const QHeaderView*>(view) == nullptr)
        addCells(out, view);
    }
    if (const auto* edit = qobject_cast<QLineEdit*>(w))
      out << Shown{n + QStringLiteral(" placeholder"), edit->placeholderText(), w};
    if (const auto* edit = qobject_cast<QPlainTextEdit*>(w))
      out << Shown{n + QStringLiteral(" placeholder"), edit->placeholderText(), w};
    if (const auto* edit = qobject_cast<QTextEdit*>(w))
      out << Shown{n + QStringLiteral(" placeholder"), edit->placeholderText(), w};
    if (const auto* spin = qobject_cast<QSpinBox*>(w))
      out << Shown{n + QStringLiteral(" suffix"), spin->suffix(), w}
          << Shown{n + QStringLiteral(" prefix"), spin->prefix(), w};
    if (const auto* spin = qobject_cast<QDoubleSpinBox*>(w))
      out << Shown{n + QStringLiteral(" suffix"), spin->suffix(), w}
          << Shown{n + QStringLiteral(" prefix"), spin->prefix(), w};
    if (const auto* spin = qobject_cast<QAbstractSpinBox*>(w))
      out << Shown{n + QStringLiteral(" specialValue"), spin->specialValueText(), w};
    if (const auto* combo = qobject_cast<QComboBox*>(w)) {
      for (int i = 0; i < combo->count(); ++i) {
        // A registry name without a readable label shows as itself (SettingsDialog's fill()):
        // an identifier, like the planner names. A language is listed under its own name.
        if (combo->itemText(i) == combo->itemData(i).toString()) continue;
        if (combo->objectName() == QLatin1String("languageCombo") && combo->itemData(i) == QLatin1String("en"))
          continue;
        out << Shown{n + QStringLiteral(" item %1").arg(i), combo->itemText(i), w};
      }
    }
  }
  for (const QAction* a : root->findChildren<QAction*>()) actions.insert(a);
  for (const QAction* a : actions) {
    if (!notOurs(a, options)) addAction(out, a);
  }
  return out;
}

// ---------------------------------------------------------------- English left in Korean

// Latin-letter words a Korean interface writes as they are: names, not words. Every entry is
// a proper name, a technical term Korean writes in Latin letters, a unit or a key's name.
inline const QSet<QString>& latinNames() {
  static const QSet<QString> names = {
      // technical terms and formats, in Latin letters in Korean too
      QStringLiteral("PDDL"), QStringLiteral("LLM"), QStringLiteral("URL"), QStringLiteral("HTTP"),
      QStringLiteral("API"), QStringLiteral("RTDE"), QStringLiteral("IPv6"), QStringLiteral("V4L2"),
      QStringLiteral("AVI"), QStringLiteral("MP4"), QStringLiteral("MKV"), QStringLiteral("3D"),
      // products, robots and planners by their names
      QStringLiteral("NeSyPlan"), QStringLiteral("UR"), QStringLiteral("UR5e"), QStringLiteral("D455"),
      QStringLiteral("OpenAI"), QStringLiteral("Grounded-SAM"), QStringLiteral("LM-cut"),
      // the LLM services of the Settings dialog's provider presets
      QStringLiteral("Azure"), QStringLiteral("OpenRouter"), QStringLiteral("vLLM"), QStringLiteral("Ollama"),
      QStringLiteral("Gemini"), QStringLiteral("Anthropic"),
      // the simulated LLM backend's and model's names (data the status bar shows)
      QStringLiteral("sim"), QStringLiteral("nesyplan-sim"),
      // units
      QStringLiteral("fps"),
      // keys, as the keyboard prints them
      QStringLiteral("Enter"), QStringLiteral("Return"), QStringLiteral("Esc"), QStringLiteral("Escape"),
      QStringLiteral("Space"), QStringLiteral("Ctrl"), QStringLiteral("Shift"), QStringLiteral("Alt"),
      QStringLiteral("Tab"), QStringLiteral("Home"), QStringLiteral("End"), QStringLiteral("Left"),
      QStringLiteral("Right"), QStringLiteral("Up"), QStringLiteral("Down"), QStringLiteral("Delete"),
      QStringLiteral("Del"), QStringLiteral("Backspace"), QStringLiteral("F2"), QStringLiteral("PgUp"),
      QStringLiteral("PgDown")};
  return names;
}

// What a walk meets that is data, not the interface's words: the scene's block and section
// names, and the domain's predicates (a PDDL atom, "(on red green)", is PDDL text).
struct DataNames {
  QSet<QString> words;
  QStringList predicates;
};

// The Latin-letter words of `shown` that are neither names (latinNames) nor data: a URL, a
// path, a file name or pattern, a dotted code (pddl.check.unknown-object), an identifier
// with an underscore (OPENAI_API_KEY), a size (1280x720), a PDDL atom of the domain's
// predicates, a quoted name ('red block'), a single letter (an axis, a unit, A*), or one of
// `data.words`. A mnemonic's letter in "(&L)" is a key, not a word.
inline QStringList englishWords(const QString& shown, const DataNames& data = {}) {
  static const QRegularExpression kData(
      QStringLiteral("https?://\\S+"                                   // a URL
                     "|(?:^|(?<=[\\s(\\[]))/\\S+"                      // an absolute path
                     "|\\*\\.[\\w.]+"                                  // a file pattern
                     "|(?<![\\w.])\\.[A-Za-z]\\w*"                     // a file name's suffix (.nesy)
                     "|\\b[\\w-]+(?:\\.[\\w-]+)+\\b"                   // a file name or a dotted code
                     "|\\b\\w*_\\w*\\b"                                // an identifier with an underscore
                     "|\\b\\d+x\\d+\\b"                                // a size
                     "|(?<![A-Za-z])'[^'\\s][^'\\n]*'(?![A-Za-z])"));  // a quoted name, not "the LLM's … model's"
  // A mnemonic: "(&L)" is a key, not a word; "Cu&t" is "Cut".
  static const QRegularExpression kMnemonic(QStringLiteral("\\(&[^&\\s]\\)|&(?=[^&\\s])"));
  static const QRegularExpression kWord(QStringLiteral("[A-Za-z][A-Za-z0-9]*(?:-[A-Za-z0-9]+)*"));
  QString rest = shown;
  rest.remove(kMnemonic);
  if (!data.predicates.isEmpty()) {
    QStringList escaped;
    for (const QString& p : data.predicates) escaped << QRegularExpression::escape(p);
    const QRegularExpression atom(
        QStringLiteral("\\((?:%1)(?:\\s+[\\w-]+)*\\s*\\)").arg(escaped.join(QLatin1Char('|'))));
    rest.replace(atom, QStringLiteral(" "));
  }
  rest.replace(kData, QStringLiteral(" "));
  QStringList out;
  for (const QRegularExpressionMatch& m : kWord.globalMatch(rest)) {
    const QString word = m.captured(0);
    // A word with a digit in it is an identifier (t3, fe80, V4L2), not English.
    static const QRegularExpression kDigit(QStringLiteral("\\d"));
    if (word.size() == 1 || word.contains(kDigit) || latinNames().contains(word) || data.words.contains(word)) continue;
    out << word;
  }
  return out;
}

}  // namespace nesy::test
