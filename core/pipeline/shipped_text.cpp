#include "pipeline/shipped_text.h"

#include <absl/strings/ascii.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "about/resource_path.h"

namespace nesy::pipeline {

std::string read_resource(const std::string& relative) {
  const std::string path = about::resource_path(relative);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " (a file NeSyPlan ships; is the installation complete?)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string trimmed(std::string_view text) {
  // (Debian's abseil has its own string_view, hence the conversion.)
  return std::string(absl::StripAsciiWhitespace(absl::string_view(text.data(), text.size())));
}

}  // namespace nesy::pipeline
