#include "widgets/translation.h"

#include <QTranslator>

namespace nesy::widgets {

bool loadTranslation(QTranslator& translator, const QLocale& locale) {
  // QTranslator walks locale.uiLanguages(): an English-first user who also lists Korean
  // would otherwise get Korean.
  if (locale.language() == QLocale::English || locale.language() == QLocale::C) return false;
  return translator.load(locale, QStringLiteral("nesyplan"), QStringLiteral("_"), QStringLiteral(":/i18n"));
}

}  // namespace nesy::widgets
