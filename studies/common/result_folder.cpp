#include "studies/common/result_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace dhsim::studies {
namespace fs = std::filesystem;
namespace {

std::atomic<int> partial_count{0};

std::string normalized(const std::string& dir) {
  if (dir.empty()) throw std::invalid_argument("--out: the results folder name is empty");
  fs::path p = fs::path(dir).lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();  // "out/" -> "out"
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == ".." || p == p.root_path()) {
    throw std::invalid_argument("--out " + dir +
                                ": name a folder of its own for the results (it is replaced as a "
                                "whole when the run completes)");
  }
  return p.string();
}

bool isResultFolder(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_empty(dir, ec) && !ec) return true;
  return fs::is_regular_file(dir / "summary.json", ec);
}

/// Removes the partial folders of `dir` left by processes that no longer run.
void removeStalePartials(const fs::path& dir) {
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  const std::string prefix = "." + dir.filename().string() + ".partial-";
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid <= 0 || pid == static_cast<long>(getpid())) continue;
    if (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code remove_ec;
    fs::remove_all(e.path(), remove_ec);
  }
}

}  // namespace

std::string ResultFolder::partialName(const std::string& dir, long pid, int n) {
  const fs::path p(dir);
  const std::string name =
      "." + p.filename().string() + ".partial-" + std::to_string(pid) + "-" + std::to_string(n);
  return (p.has_parent_path() ? p.parent_path() / name : fs::path(name)).string();
}

ResultFolder::ResultFolder(std::string dir, Mode mode) : dir_(normalized(dir)), mode_(mode) {
  const fs::path target(dir_);
  std::error_code ec;
  const bool exists = fs::exists(target, ec);
  if (exists && !fs::is_directory(target, ec))
    throw std::invalid_argument(dir_ + ": exists and is not a folder");
  if (mode == Mode::Update && !exists) throw std::invalid_argument(dir_ + ": not a folder");
  if (exists && !isResultFolder(target)) {
    throw std::invalid_argument(dir_ +
                                ": holds files but no summary.json, so it is not a dhsim result "
                                "folder; dhsim replaces its results folder as a whole, so name a "
                                "new or empty folder");
  }
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) {
      throw std::runtime_error("cannot create the parent folder of '" + dir_ +
                               "': " + ec.message());
    }
  }
  removeStalePartials(target);
  partial_ = partialName(dir_, static_cast<long>(getpid()), partial_count++);
  fs::remove_all(partial_, ec);
  if (!fs::create_directory(partial_, ec) || ec) {
    throw std::runtime_error("cannot create the folder '" + partial_ + "' for the results of '" +
                             dir_ + "': " + ec.message());
  }
  if (mode == Mode::Update) {
    for (const fs::directory_entry& e : fs::directory_iterator(target)) {
      if (!e.is_regular_file()) continue;
      const fs::path copy = fs::path(partial_) / e.path().filename();
      std::error_code link_ec;
      fs::create_hard_link(e.path(), copy, link_ec);
      if (link_ec) fs::copy_file(e.path(), copy);
    }
  }
}

ResultFolder::~ResultFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(partial_, ec);
}

std::string ResultFolder::path(const std::string& name) {
  const fs::path p(name);
  bool plain = !name.empty() && p.is_relative() && name.back() != '/';
  for (const fs::path& part : p) plain = plain && part != "." && part != ".." && !part.empty();
  if (!plain)
    throw std::invalid_argument("ResultFolder::path: '" + name +
                                "' is not a file name inside the folder");
  const fs::path file = fs::path(partial_) / p;
  if (p.has_parent_path()) fs::create_directories(file.parent_path());
  std::error_code ec;
  fs::remove(file, ec);  // a hard link to the previous result's file must not be written through
  return file.string();
}

void ResultFolder::writeJson(const std::string& name, const nlohmann::json& json) {
  const std::string file = path(name);
  std::ofstream os(file);
  os << json.dump(2) << "\n";
  os.close();
  if (!os) throw std::runtime_error("cannot write " + file);
}

void ResultFolder::copyFile(const std::string& source, const std::string& name) {
  fs::copy_file(source, path(name), fs::copy_options::overwrite_existing);
}

void ResultFolder::commitWithSummary(const nlohmann::json& summary, const nlohmann::json& timing) {
  writeJson("timing.json", timing);
  writeJson("summary.json", summary);
  commit();
}

void ResultFolder::commit() {
  if (committed_) return;
  if (commit_writer_) {
    fs::path name(dir_);
    if (name.filename().empty()) name = name.parent_path();
    try {
      commit_writer_(partial_, name.filename().string());
    } catch (const std::exception& e) {
      *commit_warnings_ << "dhsim: warning: " << commit_file_ << " not written: " << e.what()
                        << "\n";
    }
  }
  std::error_code ec;
  const bool exists = fs::exists(dir_, ec);
  if (exists && mode_ == Mode::Replace && !isResultFolder(dir_)) {
    throw std::runtime_error("cannot move the results into '" + dir_ +
                             "': it now holds files that are not a dhsim result");
  }
  if (!exists) {
    if (std::rename(partial_.c_str(), dir_.c_str()) != 0) {
      throw std::runtime_error("cannot move the results into '" + dir_ +
                               "': " + std::strerror(errno));
    }
  } else if (renameat2(AT_FDCWD, partial_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(partial_, ec);  // now the previous result
  } else if (errno == EINVAL || errno == ENOSYS) {
    // A file system without exchange: two renames, the previous result kept until the second.
    const std::string old = partial_ + ".old";
    if (std::rename(dir_.c_str(), old.c_str()) != 0 ||
        std::rename(partial_.c_str(), dir_.c_str()) != 0) {
      const int error = errno;
      if (!fs::exists(dir_, ec)) std::rename(old.c_str(), dir_.c_str());
      throw std::runtime_error("cannot move the results into '" + dir_ +
                               "': " + std::strerror(error));
    }
    fs::remove_all(old, ec);
  } else {
    throw std::runtime_error("cannot move the results into '" + dir_ +
                             "': " + std::strerror(errno));
  }
  committed_ = true;
}

void ResultFolder::commitFailure(const nlohmann::json& summary) {
  if (mode_ != Mode::Replace)
    throw std::logic_error("ResultFolder::commitFailure: only a Replace folder seals a failure");
  if (!summary.contains("status") || !summary.contains("message"))
    throw std::logic_error("ResultFolder::commitFailure: the summary needs status and message");
  for (const fs::directory_entry& e : fs::directory_iterator(partial_)) fs::remove_all(e.path());
  writeJson("summary.json", summary);
  commit();
}

int openResultFolder(std::optional<ResultFolder>& folder, const std::string& dir,
                     const std::string& command, std::ostream& err) {
  try {
    folder.emplace(dir);
  } catch (const std::invalid_argument& e) {
    err << command << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << command << ": failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

int sealFailedRun(ResultFolder& folder, nlohmann::json summary, const std::string& message,
                  const std::string& command, std::ostream& err) {
  summary["status"] = "failed";
  summary["message"] = message;
  try {
    folder.commitFailure(summary);
  } catch (const std::exception& seal) {
    err << command << ": " << seal.what() << "\n";
  }
  err << command << ": failed: " << message << "\n";
  return 1;
}

}  // namespace dhsim::studies
