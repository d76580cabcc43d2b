#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace sv::fuzz {
namespace {

struct Scratch {
  std::filesystem::path path;
  Scratch() {
    const char* tmp = std::getenv("TMPDIR");
    std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/sv-fuzz-XXXXXX";
    FuzzCheck(::mkdtemp(tmpl.data()) != nullptr, "cannot make a scratch folder under " + tmpl);
    path = tmpl;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

const std::filesystem::path& ScratchFolder() {
  static const Scratch scratch;
  return scratch.path;
}

void WriteScratchFile(const std::filesystem::path& path, std::string_view content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  FuzzCheck(static_cast<bool>(out), "cannot write the scratch file " + path.string());
}

std::pair<std::string_view, std::string_view> SplitAtNul(std::string_view text) {
  const size_t nul = text.find('\0');
  if (nul == std::string_view::npos) return {text, {}};
  return {text.substr(0, nul), text.substr(nul + 1)};
}

}  // namespace sv::fuzz
