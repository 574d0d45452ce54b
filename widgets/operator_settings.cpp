#include "widgets/operator_settings.h"

#include <QSettings>
#include <QStringList>
#include <algorithm>
#include <string>
#include <vector>

#include "llm/provider.h"

namespace nesy::widgets {
namespace {

const QString kPlannerOptionsGroup = QStringLiteral("planner/options/");

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string text(const QSettings& s, const QString& key, const std::string& fallback) {
  const QVariant v = s.value(key);
  return v.isValid() ? v.toString().toStdString() : fallback;
}

// A name from `names`, or the fallback.
std::string choice(const QSettings& s, const QString& key, const std::vector<std::string>& names,
                   const std::string& fallback) {
  const std::string v = text(s, key, fallback);
  return listed(names, v) ? v : fallback;
}

template <typename T, typename Convert>
T number(const QSettings& s, const QString& key, T fallback, Convert convert) {
  const QVariant v = s.value(key);
  if (!v.isValid()) return fallback;
  bool ok = false;
  const T value = convert(v, &ok);
  return ok ? value : fallback;
}

int integer(const QSettings& s, const QString& key, int fallback) {
  return number(s, key, fallback, [](const QVariant& v, bool* ok) { return v.toInt(ok); });
}

double real(const QSettings& s, const QString& key, double fallback) {
  return number(s, key, fallback, [](const QVariant& v, bool* ok) { return v.toDouble(ok); });
}

bool flag(const QSettings& s, const QString& key, bool fallback) {
  const QVariant v = s.value(key);
  return v.isValid() ? v.toBool() : fallback;
}

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

// The choices a provider and a reasoning effort may take, "" (the URL's, none sent) first.
std::vector<std::string> providerIds() {
  std::vector<std::string> ids{""};
  for (const llm::Provider& p : llm::providers()) ids.emplace_back(p.id);
  return ids;
}

std::vector<std::string> reasoningEfforts() {
  std::vector<std::string> efforts{""};
  efforts.insert(efforts.end(), llm::reasoning_efforts().begin(), llm::reasoning_efforts().end());
  return efforts;
}

}  // namespace

void OperatorSettings::load(QSettings& s) {
  const pipeline::PartsSpec d;
  pipeline::PartsSpec& p = parts;
  p = d;
  p.llm = choice(s, QStringLiteral("llm/backend"), llm::backend_names(), d.llm);
  p.base_url = text(s, QStringLiteral("llm/baseUrl"), d.base_url);
  if (s.contains(QStringLiteral("llm/model"))) p.model = text(s, QStringLiteral("llm/model"), {});
  p.api_key_env = text(s, QStringLiteral("llm/apiKeyEnv"), d.api_key_env);
  p.provider = choice(s, QStringLiteral("llm/provider"), providerIds(), d.provider);
  p.reasoning_effort = choice(s, QStringLiteral("llm/reasoningEffort"), reasoningEfforts(), d.reasoning_effort);
  p.image_detail = choice(s, QStringLiteral("llm/imageDetail"), llm::image_details(), d.image_detail);
  p.stream = flag(s, QStringLiteral("llm/stream"), d.stream);
  p.cassette = text(s, QStringLiteral("llm/cassette"), d.cassette);
  p.seed = number(s, QStringLiteral("llm/seed"), d.seed, [](const QVariant& v, bool* ok) { return v.toULongLong(ok); });
  p.sim_faults = choice(s, QStringLiteral("llm/simFaults"), pipeline::fault_profile_names(), d.sim_faults);
  p.repair_probability = std::clamp(real(s, QStringLiteral("llm/repairProbability"), d.repair_probability), 0.0, 1.0);
  p.record = text(s, QStringLiteral("llm/record"), d.record);

  p.replanning.max_replans =
      std::clamp(integer(s, QStringLiteral("pipeline/maxReplans"), d.replanning.max_replans), 0, 100);
  p.replanning.fallback_translator =
      flag(s, QStringLiteral("pipeline/fallbackTranslator"), d.replanning.fallback_translator);
  p.closed_loop = flag(s, QStringLiteral("pipeline/closedLoop"), d.closed_loop);

  p.planner = choice(s, QStringLiteral("planner/name"), planner::planner_names(), d.planner);
  p.planner_time_limit = real(s, QStringLiteral("planner/timeLimit"), d.planner_time_limit);
  if (p.planner_time_limit <= 0) p.planner_time_limit = d.planner_time_limit;
  // The chosen planner's options as saved (none saved: its defaults); unknown options and
  // choices are dropped. Nothing saved at all keeps the spec's default options.
  if (s.contains(QStringLiteral("planner/name"))) {
    p.planner_options.clear();
    const QString group = kPlannerOptionsGroup + q(p.planner);
    s.beginGroup(group);
    const QStringList keys = s.childKeys();
    s.endGroup();
    const planner::PlannerInfo* info = planner::find_planner(p.planner);
    for (const QString& key : keys) {
      const planner::PlannerOption* o = info->option(key.toStdString());
      const std::string value = text(s, group + QLatin1Char('/') + key, {});
      if (o != nullptr && (o->choices.empty() || listed(o->choices, value))) p.planner_options[o->name] = value;
    }
  }

  p.detector = choice(s, QStringLiteral("perception/detector"), pipeline::detector_names(), d.detector);
  p.detector_url = text(s, QStringLiteral("perception/detectorUrl"), d.detector_url);
  p.camera = text(s, QStringLiteral("perception/camera"), d.camera);

  p.executor = choice(s, QStringLiteral("execution/executor"), pipeline::executor_names(), d.executor);
  p.left_controller = text(s, QStringLiteral("execution/leftController"), d.left_controller);
  p.right_controller = text(s, QStringLiteral("execution/rightController"), d.right_controller);

  language = s.value(QStringLiteral("interface/language")).toString();
  if (!languageCodes().contains(language)) language.clear();
}

void OperatorSettings::save(QSettings& s) const {
  const pipeline::PartsSpec& p = parts;
  s.setValue(QStringLiteral("llm/backend"), q(p.llm));
  s.setValue(QStringLiteral("llm/baseUrl"), q(p.base_url));
  if (p.model) {
    s.setValue(QStringLiteral("llm/model"), q(*p.model));
  } else {
    s.remove(QStringLiteral("llm/model"));
  }
  // The variable's name. Its value is the environment's and is never read here.
  s.setValue(QStringLiteral("llm/apiKeyEnv"), q(p.api_key_env));
  s.setValue(QStringLiteral("llm/provider"), q(p.provider));
  s.setValue(QStringLiteral("llm/reasoningEffort"), q(p.reasoning_effort));
  s.setValue(QStringLiteral("llm/imageDetail"), q(p.image_detail));
  s.setValue(QStringLiteral("llm/stream"), p.stream);
  s.setValue(QStringLiteral("llm/cassette"), q(p.cassette));
  s.setValue(QStringLiteral("llm/seed"), QVariant::fromValue<qulonglong>(p.seed));
  s.setValue(QStringLiteral("llm/simFaults"), q(p.sim_faults));
  s.setValue(QStringLiteral("llm/repairProbability"), p.repair_probability);
  s.setValue(QStringLiteral("llm/record"), q(p.record));

  s.setValue(QStringLiteral("pipeline/maxReplans"), p.replanning.max_replans);
  s.setValue(QStringLiteral("pipeline/fallbackTranslator"), p.replanning.fallback_translator);
  s.setValue(QStringLiteral("pipeline/closedLoop"), p.closed_loop);

  s.setValue(QStringLiteral("planner/name"), q(p.planner));
  s.setValue(QStringLiteral("planner/timeLimit"), p.planner_time_limit);
  const QString group = kPlannerOptionsGroup + q(p.planner);
  s.remove(group);  // options the planner no longer has set fall back to their defaults
  for (const auto& [key, value] : p.planner_options) s.setValue(group + QLatin1Char('/') + q(key), q(value));

  s.setValue(QStringLiteral("perception/detector"), q(p.detector));
  s.setValue(QStringLiteral("perception/detectorUrl"), q(p.detector_url));
  s.setValue(QStringLiteral("perception/camera"), q(p.camera));

  s.setValue(QStringLiteral("execution/executor"), q(p.executor));
  s.setValue(QStringLiteral("execution/leftController"), q(p.left_controller));
  s.setValue(QStringLiteral("execution/rightController"), q(p.right_controller));

  s.setValue(QStringLiteral("interface/language"), language);
}

QLocale OperatorSettings::locale() const {
  return language.isEmpty() ? QLocale::system() : QLocale(language);
}

QStringList OperatorSettings::languageCodes() {
  return {QString(), QStringLiteral("en"), QStringLiteral("ko")};
}

}  // namespace nesy::widgets
