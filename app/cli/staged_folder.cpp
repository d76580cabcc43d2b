#include "app/cli/staged_folder.h"

#include <cerrno>
#include <cstdlib>
#include <system_error>

#include "app/cli/cli_args.h"

namespace sv::app {
namespace fs = std::filesystem;
namespace {

// Moves the entries of `from` into the existing folder `to`, merging sub-folders.
void MoveInto(const fs::path& from, const fs::path& to, std::error_code& ec) {
  for (const fs::directory_entry& e : fs::directory_iterator(from, ec)) {
    const fs::path dest = to / e.path().filename();
    if (e.is_directory(ec) && fs::is_directory(dest, ec)) {
      MoveInto(e.path(), dest, ec);
    } else {
      fs::rename(e.path(), dest, ec);
    }
    if (ec) return;
  }
}

bool IsEmptyFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && fs::is_empty(p, ec) && !ec;
}

}  // namespace

StagedFolder::StagedFolder(const fs::path& target, const std::string& command) : target_(target), command_(command) {
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw UsageError(command_ + ": " + target_.string() + ": is a file, not a folder");
  fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  // The first missing ancestor, to remove again if the command fails.
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_parent_ = p;
    if (p == p.parent_path()) break;
  }
  fs::create_directories(parent, ec);
  if (ec) {
    created_parent_.clear();
    throw UsageError(command_ + ": " + target_.string() + ": cannot create the folder: " + ec.message());
  }
  std::string tmpl = (parent / ("." + target_.filename().string() + ".tmp-XXXXXX")).string();
  if (!::mkdtemp(tmpl.data())) {
    const std::string why = std::error_code(errno, std::generic_category()).message();
    if (!created_parent_.empty()) fs::remove_all(created_parent_, ec);
    created_parent_.clear();
    throw UsageError(command_ + ": " + target_.string() + ": cannot create the folder: " + why);
  }
  staging_ = tmpl;
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!created_parent_.empty()) fs::remove_all(created_parent_, ec);
}

std::string StagedFolder::InTermsOfTarget(std::string message) const {
  const std::string from = staging_.string(), to = target_.string();
  for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size()))
    message.replace(at, from.size(), to);
  return message;
}

void StagedFolder::Commit() {
  std::error_code ec;
  if (!fs::exists(target_, ec) || IsEmptyFolder(target_)) {
    fs::rename(staging_, target_, ec);  // replaces an empty folder
  } else {
    MoveInto(staging_, target_, ec);
    if (!ec) fs::remove_all(staging_, ec);
  }
  if (ec) throw UsageError(command_ + ": " + target_.string() + ": cannot move the result into place: " + ec.message());
  committed_ = true;
}

}  // namespace sv::app
