#pragma once
// A results folder the user names, written atomically.
//
// Files go into a fresh hidden sibling, ".NAME.partial-PID-N", and commit() moves it into place in
// one step: an existing result folder is exchanged with it (renameat2 RENAME_EXCHANGE) and then
// removed, so DIR always holds either the whole previous result or the whole new one. A run that
// fails before commit() removes its partial folder in the destructor; a run that is killed leaves
// only the partial sibling (never a folder under the name asked for), which the next run into the
// same DIR removes once its process is gone.
//
// DIR must be absent, empty, or a dhsim result folder (one with a summary.json): anything else is
// refused rather than replaced. A command that adds a file to an existing result (dhsim verify)
// opens it with `update`: the partial folder starts as a copy of DIR (hard links where possible).

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

namespace dhsim::studies {

class ResultFolder {
 public:
  enum class Mode {
    Replace,  ///< the result is the files this run writes
    Update,   ///< the result is DIR's files plus those this run writes (or rewrites)
  };

  /// Creates the partial folder beside `dir` (and `dir`'s parents). Throws std::invalid_argument
  /// if `dir` is a file or a folder that is neither empty nor a dhsim result (or, for Update, not
  /// a folder), std::runtime_error if the file system refuses.
  explicit ResultFolder(std::string dir, Mode mode = Mode::Replace);
  ~ResultFolder();
  ResultFolder(const ResultFolder&) = delete;
  ResultFolder& operator=(const ResultFolder&) = delete;

  /// The folder the result will have once committed.
  const std::string& dir() const { return dir_; }
  /// Where to write `name` (a file name, or "folder/file" inside the result, its folders created)
  /// during the run: inside the partial folder. Throws std::invalid_argument for an absolute
  /// name, an empty one, or one with a "." or ".." part.
  std::string path(const std::string& name);
  void writeJson(const std::string& name, const nlohmann::json& json);
  /// Copies the file `source` into the result as `name` (the scenario a run read, say).
  void copyFile(const std::string& source, const std::string& name);
  /// A file written into the result from the files already in it, as the result is committed:
  /// called with the partial folder and the result's name (the last part of dir()).
  using CommitWriter = std::function<void(const std::string& partial_dir, const std::string& name)>;
  /// Has commit() first call `writer` (report.html: studies/report/result_report.h), so that the
  /// file comes with the files it is made from. A `file` that cannot be written is a warning on
  /// `warnings`, never a lost result.
  void writeOnCommit(const std::string& file, CommitWriter writer, std::ostream& warnings) {
    commit_file_ = file;
    commit_writer_ = std::move(writer);
    commit_warnings_ = &warnings;
  }
  /// Moves the partial folder into place (see the file comment). Throws std::runtime_error if the
  /// file system refuses; the previous result is then untouched.
  void commit();
  /// Writes summary.json (the result's numbers) and timing.json (its wall-clock times, kept apart
  /// so that the same input gives the same summary), then commits.
  void commitWithSummary(const nlohmann::json& summary, const nlohmann::json& timing);
  /// Seals a failed run (Replace mode): drops every file written so far, writes `summary` (which
  /// must say the status and the message) as summary.json and commits, so that DIR says the run
  /// failed and holds nothing that could pass for its result.
  void commitFailure(const nlohmann::json& summary);

  /// Name of the hidden partial folder of `dir` for process `pid` and sequence number `n`.
  static std::string partialName(const std::string& dir, long pid, int n);

 private:
  std::string dir_;
  std::string partial_;
  Mode mode_;
  bool committed_ = false;
  std::string commit_file_;
  CommitWriter commit_writer_;  ///< set: writes commit_file_ on commit
  std::ostream* commit_warnings_ = nullptr;
};

/// Opens `folder` as the result folder `dir` of a command run (`command` as its messages name it,
/// "dhsim gait"). Returns 0, or, when it cannot be opened (the reason printed to `err`), the exit
/// code: 2 for a folder that is refused (bad input), 1 when the file system fails.
int openResultFolder(std::optional<ResultFolder>& folder, const std::string& dir,
                     const std::string& command, std::ostream& err);

/// Seals a run that failed with `message`: `summary` with status "failed" and the message as
/// summary.json (ResultFolder::commitFailure), the message on `err`. Returns the exit code 1.
int sealFailedRun(ResultFolder& folder, nlohmann::json summary, const std::string& message,
                  const std::string& command, std::ostream& err);

}  // namespace dhsim::studies
