#include "pddl/source_text.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace nesy::pddl {

std::optional<SourceText> read_source(const std::string& path, Diagnostics& diagnostics) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    diagnostics.error("pddl.input.unreadable", path, {}, "cannot open '" + path + "': no such file");
    return std::nullopt;
  }
  if (std::filesystem::is_directory(status)) {
    diagnostics.error("pddl.input.unreadable", path, {}, "'" + path + "' is a directory, not a PDDL file");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error("pddl.input.unreadable", path, {}, "cannot open '" + path + "': " + std::strerror(errno));
    return std::nullopt;
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxSourceBytes) {
    diagnostics.error("pddl.input.too-large", path, {},
                      "'" + path + "' is " + std::to_string(size >> 20) + " MiB; the limit is " +
                          std::to_string(kMaxSourceBytes >> 20) + " MiB");
    return std::nullopt;
  }
  SourceText source{path, {}};
  if (!ec && std::filesystem::is_regular_file(status)) {
    // One allocation of the exact size: a 100 MB file costs 100 MB, not a stream's 2-3x.
    source.text.resize(static_cast<std::size_t>(size));
    in.read(source.text.data(), static_cast<std::streamsize>(size));
    source.text.resize(static_cast<std::size_t>(in.gcount()));
  } else {
    std::ostringstream content;  // a pipe or device: size unknown
    content << in.rdbuf();
    source.text = std::move(content).str();
  }
  return source;
}

}  // namespace nesy::pddl
