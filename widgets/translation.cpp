#include "widgets/translation.h"

#include <QLibraryInfo>
#include <QTranslator>

namespace nesy::widgets {

namespace {

// QTranslator walks locale.uiLanguages(): an English-first user who also lists Korean would
// otherwise get Korean.
bool english(const QLocale& locale) {
  return locale.language() == QLocale::English || locale.language() == QLocale::C;
}

}  // namespace

bool loadTranslation(QTranslator& translator, const QLocale& locale) {
  if (english(locale)) return false;
  return translator.load(locale, QStringLiteral("nesyplan"), QStringLiteral("_"), QStringLiteral(":/i18n"));
}

bool loadQtTranslation(QTranslator& translator, const QLocale& locale) {
  if (english(locale)) return false;
  return translator.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                         QLibraryInfo::path(QLibraryInfo::TranslationsPath));
}

}  // namespace nesy::widgets
