// libFuzzer target for the PDDL front end: lexer, parser (with error recovery), static
// checker, writer, plan validator and diagnostic formatter.
//
// The first byte of the input chooses the mode (byte % 3); the rest is the text:
//   0  a domain:  parse_domain; when it parsed cleanly, check_domain, and the writer's
//                 round trip: parse_domain(write_domain(d)) must give no error and == d.
//   1  a problem against the fixed blocksworld domain: parse_problem; when it parsed
//                 cleanly, check_problem and the same round trip through write_problem.
//   2  a plan against the fixed problem examples/stack.pddl: parse_plan + validate_plan;
//                 when it parsed cleanly, the round trip through write_plan (same
//                 steps, and the cost line reads back as the validated cost).
// The seed files (tests/fuzz/make_seeds.sh) start with '0', '1' or '2' accordingly.
// Every diagnostic is formatted with format_diagnostic and the list with
// diagnostics_to_json, whose output must be valid JSON.
//
// A broken invariant is __builtin_trap(): libFuzzer reports it as a crash and keeps the
// input. The fixed domain and problem are read once, from NESY_FUZZ_RESOURCE_DIR.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>

#include "pddl/checker.h"
#include "pddl/diagnostic_format.h"
#include "pddl/domain_index.h"
#include "pddl/parse.h"
#include "pddl/plan_validator.h"
#include "pddl/writer.h"

#ifndef NESY_FUZZ_RESOURCE_DIR
#error "NESY_FUZZ_RESOURCE_DIR must name the resources/ directory"
#endif

namespace {

using namespace nesy::pddl;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_pddl: invariant broken: %s\n", what);
  __builtin_trap();
}

std::string read_resource(const char* relative) {
  const std::string path = std::string(NESY_FUZZ_RESOURCE_DIR) + "/" + relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "fuzz_pddl: cannot read %s\n", path.c_str());
    std::abort();
  }
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The blocksworld domain and the stack problem, parsed and checked once. DomainIndex keeps
// views into the Domain, so both live (at stable addresses) for the whole run.
struct Fixture {
  std::string domain_text;
  std::string problem_text;
  Domain domain;
  Problem problem;
  std::unique_ptr<DomainIndex> index;
};

const Fixture& fixture() {
  static const Fixture* f = [] {
    auto* fx = new Fixture;
    fx->domain_text = read_resource("domains/blocksworld.pddl");
    fx->problem_text = read_resource("domains/examples/stack.pddl");
    Diagnostics diags;
    auto d = parse_domain(fx->domain_text, "blocksworld.pddl", diags);
    if (!d || diags.has_errors()) {
      std::fprintf(stderr, "fuzz_pddl: the fixed domain does not parse\n");
      std::abort();
    }
    fx->domain = std::move(*d);
    check_domain(fx->domain, "blocksworld.pddl", diags);
    fx->index = std::make_unique<DomainIndex>(fx->domain);
    auto p = parse_problem(fx->problem_text, "stack.pddl", diags);
    if (!p || diags.has_errors()) {
      std::fprintf(stderr, "fuzz_pddl: the fixed problem does not parse\n");
      std::abort();
    }
    fx->problem = std::move(*p);
    check_problem(*fx->index, fx->problem, "stack.pddl", diags);
    if (diags.has_errors()) {
      std::fprintf(stderr, "fuzz_pddl: the fixed domain or problem does not check\n");
      std::abort();
    }
    return fx;
  }();
  return *f;
}

// format_diagnostic on every diagnostic (with the text it points into) and the JSON form,
// which must parse back as JSON with one entry per diagnostic.
void exercise_formatter(const Diagnostics& diags, std::string_view text) {
  std::size_t total = 0;
  for (const Diagnostic& d : diags.items()) {
    total += format_diagnostic(d, text).size();
    total += format_diagnostic(d, {}).size();
  }
  if (diags.items().empty() != (total == 0)) fail("format_diagnostic returned an empty string");
  const std::string json = diagnostics_to_json(diags.items());
  try {
    const nlohmann::json parsed = nlohmann::json::parse(json);
    if (!parsed.contains("diagnostics") || parsed["diagnostics"].size() != diags.items().size()) {
      fail("diagnostics_to_json: wrong shape");
    }
  } catch (const nlohmann::json::exception& e) {
    std::fprintf(stderr, "fuzz_pddl: diagnostics_to_json output is not JSON: %s\n", e.what());
    fail("diagnostics_to_json output is not JSON");
  }
}

void dump_round_trip(std::string_view written, const Diagnostics& diags) {
  std::fprintf(stderr, "---- written ----\n%.*s\n---- re-parse diagnostics ----\n", static_cast<int>(written.size()),
               written.data());
  for (const Diagnostic& d : diags.items()) std::fprintf(stderr, "%s", format_diagnostic(d, written).c_str());
}

void fuzz_domain(std::string_view text) {
  Diagnostics diags;
  const std::optional<Domain> domain = parse_domain(text, "fuzz-domain.pddl", diags);
  const bool parsed_clean = domain && !diags.has_errors();
  if (parsed_clean) {
    check_domain(*domain, "fuzz-domain.pddl", diags);
    const DomainIndex index(*domain);
    (void)index.has_type_cycle();
  }
  exercise_formatter(diags, text);
  if (!parsed_clean) return;

  const std::string written = write_domain(*domain);
  Diagnostics again;
  const std::optional<Domain> reread = parse_domain(written, "written-domain.pddl", again);
  exercise_formatter(again, written);
  if (!reread || again.has_errors()) {
    dump_round_trip(written, again);
    fail("write_domain output does not parse cleanly");
  }
  if (!(*reread == *domain)) {
    dump_round_trip(written, again);
    fail("parse_domain(write_domain(d)) != d");
  }
}

void fuzz_problem(std::string_view text) {
  const Fixture& fx = fixture();
  Diagnostics diags;
  const std::optional<Problem> problem = parse_problem(text, "fuzz-problem.pddl", diags);
  const bool parsed_clean = problem && !diags.has_errors();
  // As analyze() does: semantic checks only after a clean parse.
  if (parsed_clean) check_problem(*fx.index, *problem, "fuzz-problem.pddl", diags);
  exercise_formatter(diags, text);
  if (!parsed_clean) return;

  const std::string written = write_problem(*problem);
  Diagnostics again;
  const std::optional<Problem> reread = parse_problem(written, "written-problem.pddl", again);
  exercise_formatter(again, written);
  if (!reread || again.has_errors()) {
    dump_round_trip(written, again);
    fail("write_problem output does not parse cleanly");
  }
  if (!(*reread == *problem)) {
    dump_round_trip(written, again);
    fail("parse_problem(write_problem(p)) != p");
  }
}

void fuzz_plan(std::string_view text) {
  const Fixture& fx = fixture();
  Diagnostics diags;
  const std::optional<Plan> plan = parse_plan(text, "fuzz.plan", diags);
  const bool parsed_clean = plan && !diags.has_errors();
  std::optional<PlanValidation> result;
  // A plan keeps only the steps that parsed whole, so even a plan with syntax errors is a
  // well-formed input for validate_plan (the CLI validates only clean plans).
  if (plan) result = validate_plan(*fx.index, fx.problem, *plan, "fuzz.plan", diags);
  exercise_formatter(diags, text);
  if (result) {
    if (result->steps_applied > plan->steps.size()) fail("validate_plan applied more steps than the plan has");
    if (result->valid && (result->failed_step || result->steps_applied != plan->steps.size())) {
      fail("validate_plan: a valid plan with a failed step");
    }
  }
  if (!parsed_clean || !result) return;

  const std::string written = write_plan(*plan, result->cost, result->unit_cost);
  Diagnostics again;
  const std::optional<Plan> reread = parse_plan(written, "written.plan", again);
  exercise_formatter(again, written);
  if (!reread || again.has_errors()) {
    dump_round_trip(written, again);
    fail("write_plan output does not parse cleanly");
  }
  if (reread->steps != plan->steps || reread->declared_cost != result->cost) {
    dump_round_trip(written, again);
    fail("parse_plan(write_plan(p)) has other steps or cost");
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  (void)fixture();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 3) {
    case 0:
      fuzz_domain(text);
      break;
    case 1:
      fuzz_problem(text);
      break;
    default:
      fuzz_plan(text);
      break;
  }
  return 0;
}
