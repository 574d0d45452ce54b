#pragma once

#include <QLocale>

class QTranslator;

namespace nesy::widgets {

// Loads NeSyPlan's own translation for `locale` (built into the binary under :/i18n from
// translations/nesyplan_<lang>.ts). English is the source language: for it, and for any
// language without a translation, this returns false and the source strings show.
[[nodiscard]] bool loadTranslation(QTranslator& translator, const QLocale& locale);

// Loads Qt's own translation for `locale` (qtbase_<lang>.qm from QLibraryInfo's
// TranslationsPath; Debian's qt6-translations-l10n): the standard buttons (Save, Discard,
// Cancel), the file dialogs, the editors' context menus. False for English, as above, and
// when the file is not installed.
[[nodiscard]] bool loadQtTranslation(QTranslator& translator, const QLocale& locale);

}  // namespace nesy::widgets
