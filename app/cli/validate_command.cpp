#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "pddl/analysis.h"
#include "pddl/diagnostic_format.h"
#include "pddl/domain_index.h"
#include "pddl/parse.h"
#include "pddl/plan_validator.h"

namespace nesy::cli {
namespace {

struct ValidateOptions {
  std::string domain;
  std::string problem;
  std::string plan;
  bool json = false;
};

int run_validate(const ValidateOptions& o) {
  pddl::Diagnostics diags;
  const auto domain = pddl::read_source(o.domain, diags);
  const auto problem = pddl::read_source(o.problem, diags);
  const auto plan_text = pddl::read_source(o.plan, diags);

  std::optional<pddl::PlanValidation> result;
  if (domain && problem && plan_text) {
    pddl::Analysis analysis = pddl::analyze(*domain, &*problem);
    diags.append(analysis.diagnostics);
    if (analysis.ok() && analysis.problem) {
      const auto plan = pddl::parse_plan(plan_text->text, plan_text->path, diags);
      if (plan && !diags.has_errors()) {
        const pddl::DomainIndex index(*analysis.domain);
        result = pddl::validate_plan(index, *analysis.problem, *plan, plan_text->path, diags);
      }
    }
  }
  const bool valid = result && result->valid;

  if (o.json) {
    nlohmann::json out = nlohmann::json::parse(pddl::diagnostics_to_json(diags.items()));
    out["valid"] = valid;
    if (result) {
      out["cost"] = result->cost;
      out["steps_applied"] = result->steps_applied;
      out["failed_step"] = result->failed_step ? nlohmann::json(*result->failed_step + 1) : nlohmann::json(nullptr);
      out["failed_literals"] = result->failed_literals;
    }
    std::cout << out.dump(2) << "\n";
  } else {
    for (const pddl::Diagnostic& d : diags.items()) {
      const pddl::SourceText* files[] = {domain ? &*domain : nullptr, problem ? &*problem : nullptr,
                                         plan_text ? &*plan_text : nullptr};
      std::string_view text;
      for (const pddl::SourceText* f : files) {
        if (f != nullptr && f->path == d.file) text = f->text;
      }
      std::cout << pddl::format_diagnostic(d, text);
    }
    if (valid) {
      std::cout << "Plan valid: " << result->steps_applied << " steps, cost " << result->cost
                << (result->unit_cost ? " (unit cost)" : "") << "\n";
    } else {
      std::cout << "Plan invalid\n";
    }
  }
  return valid ? kExitOk : kExitErrors;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand("validate", "Check that a plan solves a problem, step by step");
  sub->add_option("DOMAIN", options->domain, "domain file")->required();
  sub->add_option("PROBLEM", options->problem, "problem file")->required();
  sub->add_option("PLAN", options->plan, "plan file (IPC format)")->required();
  sub->add_flag("--json", options->json, "print the result as JSON");
  sub->footer("Exit status: 0 valid, 1 invalid (or input errors), 2 usage.");
  return [options] { return run_validate(*options); };
}

}  // namespace nesy::cli
