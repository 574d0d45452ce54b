#pragma once

// Text the pipeline reads from the files NeSyPlan ships (the domain, the prompts' example).

#include <string>
#include <string_view>

namespace nesy::pipeline {

// The file at `relative` under the resource folder. A missing one is a broken installation,
// said as such (std::runtime_error), not an empty prompt or domain the LLM is then blamed for.
[[nodiscard]] std::string read_resource(const std::string& relative);

// `text` without leading and trailing ASCII whitespace.
[[nodiscard]] std::string trimmed(std::string_view text);

}  // namespace nesy::pipeline
