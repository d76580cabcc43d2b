#pragma once
// An output folder that appears whole or not at all (DESIGN.md, convention 12, for folders): a
// command writes into a hidden temporary folder beside the target, and Commit() moves the result
// into place, renaming the whole folder when the target does not exist yet (or is an empty
// folder), else moving file by file into it. Destroyed without Commit() (a failure, an
// exception), it removes the temporary folder and any parent folders it had to create, so the
// target is left as it was.
#include <filesystem>
#include <string>

namespace sv::app {

class StagedFolder {
 public:
  // Throws UsageError naming `command` and the target when the target is a file or the
  // temporary folder cannot be made.
  StagedFolder(const std::filesystem::path& target, const std::string& command);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where the command writes.
  const std::filesystem::path& path() const { return staging_; }
  // `message` with the temporary folder's path replaced by the target's, so that an error
  // names the folder the user gave.
  std::string InTermsOfTarget(std::string message) const;
  // Moves the result into the target; throws UsageError naming the target on failure.
  void Commit();

 private:
  std::filesystem::path target_, staging_, created_parent_;
  std::string command_;
  bool committed_ = false;
};

}  // namespace sv::app
