#include "studies/sweep/sweep_runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/simulation/trajectory_io.h"

extern char** environ;

namespace dhsim::studies {
namespace {

namespace fs = std::filesystem;

/// The file that marks a folder as a sweep folder.
constexpr const char* kSweepMarker = ".dhsim-sweep";

std::string scenarioText(const SweepFile& sweep, size_t index) {
  YAML::Emitter out;
  out << sweep.cases[index].scenario;
  return std::string("# ") + sweep.name + ", " + sweep.cases[index].id + " (dhsim sweep)\n" +
         out.c_str() + "\n";
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path casePath(const SweepLayout& l, const std::string& id) {
  return fs::path(l.dir) / "cases" / id;
}
fs::path scenarioPath(const SweepLayout& l, const std::string& id) {
  return fs::path(l.dir) / "scenarios" / (id + ".yaml");
}
fs::path recordPath(const SweepLayout& l, const std::string& id) {
  return fs::path(l.dir) / "records" / (id + ".json");
}
fs::path logPath(const SweepLayout& l, const std::string& id) {
  return fs::path(l.dir) / "logs" / (id + ".log");
}

/// summary.json's top-level numbers, booleans and strings (but its source path; its own id, status
/// and reason as study_id, study_status, study_reason), and the named metrics (null where the
/// pointer finds nothing).
nlohmann::json headlineNumbers(const SweepFile& sweep, const nlohmann::json& summary) {
  nlohmann::json out = nlohmann::json::object();
  if (!summary.is_object()) return out;
  for (auto it = summary.begin(); it != summary.end(); ++it) {
    if (it.key() == "source") continue;
    const bool own = it.key() == "id" || it.key() == "status" || it.key() == "reason";
    if (it->is_number() || it->is_boolean() || it->is_string())
      out[own ? "study_" + it.key() : it.key()] = *it;
  }
  for (const auto& [name, pointer] : sweep.metrics) {
    const nlohmann::json::json_pointer p(pointer);
    out[name] = summary.contains(p) ? summary.at(p) : nlohmann::json();
  }
  return out;
}

std::string lastLine(const std::string& text) {
  size_t end = text.find_last_not_of("\n\r ");
  if (end == std::string::npos) return "";
  const size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1,
                     end + 1 - (start == std::string::npos ? 0 : start + 1));
}

void fillMetrics(const SweepFile& sweep, const SweepLayout& layout, SweepCaseResult& r) {
  const fs::path summary = casePath(layout, r.id) / "summary.json";
  if (!fs::exists(summary)) return;
  try {
    const nlohmann::json j = nlohmann::json::parse(readText(summary));
    r.metrics = headlineNumbers(sweep, j);
    if (r.status == "failed" && r.reason.empty() && j.contains("message") &&
        j["message"].is_string())
      r.reason = j["message"].get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    r.status = "failed";
    r.reason = "summary.json is not valid JSON: " + std::string(e.what());
  }
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csvValue(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return csvField(v.get<std::string>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.dump();
}

}  // namespace

std::vector<size_t> prepareSweepFolder(const SweepFile& sweep, const SweepLayout& layout,
                                       bool resume) {
  const fs::path dir(layout.dir);
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir))
      throw std::invalid_argument("--out " + layout.dir + ": is a file, not a folder");
    if (!fs::is_empty(dir) && !fs::exists(dir / kSweepMarker)) {
      throw std::invalid_argument("--out " + layout.dir +
                                  ": a folder that is neither empty nor a dhsim sweep (no " +
                                  kSweepMarker + "); refusing to write into it");
    }
  }
  if (!resume) {
    for (const char* sub : {"cases", "scenarios", "records", "logs", "plots"})
      fs::remove_all(dir / sub);
    fs::remove(dir / "sweep.csv");
    fs::remove(dir / "sweep.json");
  }
  for (const char* sub : {"cases", "scenarios", "records", "logs"})
    fs::create_directories(dir / sub);
  engine::writeFileAtomically((dir / kSweepMarker).string(), "dhsim sweep " + sweep.name + "\n");
  engine::writeFileAtomically((dir / "sweep.yaml").string(), readText(sweep.source));
  std::vector<size_t> todo;
  for (size_t i = 0; i < sweep.cases.size(); ++i) {
    const std::string& id = sweep.cases[i].id;
    const std::string text = scenarioText(sweep, i);
    const fs::path scenario = scenarioPath(layout, id);
    const bool same = fs::exists(scenario) && readText(scenario) == text;
    if (resume && same && fs::exists(recordPath(layout, id))) continue;
    fs::remove(recordPath(layout, id));
    if (!same) engine::writeFileAtomically(scenario.string(), text);
    todo.push_back(i);
  }
  return todo;
}

long startSweepCase(const SweepFile& sweep, size_t index, const SweepLayout& layout) {
  const std::string& id = sweep.cases[index].id;
  const std::string scenario = scenarioPath(layout, id).string();
  const std::string out = casePath(layout, id).string();
  const std::string log = logPath(layout, id).string();
  std::vector<std::string> args = {layout.executable, sweep.study, "--scenario",
                                   scenario,          "--out",     out};
  if (sweep.study_spec->has_quiet) args.push_back("--quiet");
  if (!layout.case_reports) args.push_back("--no-report");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int error =
      posix_spawn(&pid, layout.executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw std::runtime_error("cannot start " + layout.executable + " for " + id + ": " +
                             std::strerror(error));
  }
  return pid;
}

SweepCaseResult finishSweepCase(const SweepFile& sweep, size_t index, const SweepLayout& layout,
                                int wait_status, double wall_s) {
  SweepCaseResult r;
  r.id = sweep.cases[index].id;
  r.wall_s = wall_s;
  r.worker = layout.worker;
  if (WIFEXITED(wait_status)) {
    r.exit_code = WEXITSTATUS(wait_status);
  } else if (WIFSIGNALED(wait_status)) {
    r.exit_code = 128 + WTERMSIG(wait_status);
    r.reason = std::string("killed by signal ") + std::to_string(WTERMSIG(wait_status)) + " (" +
               strsignal(WTERMSIG(wait_status)) + ")";
  }
  r.status = r.exit_code == 0 ? "ok" : "failed";
  fillMetrics(sweep, layout, r);
  if (r.status == "failed" && r.reason.empty()) {
    r.reason = lastLine(readText(logPath(layout, r.id)));
    if (r.reason.empty()) r.reason = "exit code " + std::to_string(r.exit_code);
  }
  // The sweep folder's own files by their names inside it, so that the table reads the same
  // wherever the folder is.
  const std::string prefix = (fs::path(layout.dir) / "").string();
  for (size_t at; (at = r.reason.find(prefix)) != std::string::npos;)
    r.reason.erase(at, prefix.size());
  engine::writeFileAtomically(recordPath(layout, r.id).string(),
                              sweepCaseRecordJson(r).dump(2) + "\n");
  return r;
}

SweepCaseResult runSweepCase(const SweepFile& sweep, size_t index, const SweepLayout& layout) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = static_cast<pid_t>(startSweepCase(sweep, index, layout));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return finishSweepCase(sweep, index, layout, status, wall);
}

nlohmann::json sweepCaseRecordJson(const SweepCaseResult& r) {
  return {{"id", r.id},         {"status", r.status},
          {"reason", r.reason}, {"exit_code", r.exit_code},
          {"wall_s", r.wall_s}, {"worker", r.worker}};
}

SweepCaseResult sweepCaseFromRecordJson(const nlohmann::json& j) {
  SweepCaseResult r;
  r.id = j.at("id").get<std::string>();
  r.status = j.at("status").get<std::string>();
  r.reason = j.at("reason").get<std::string>();
  r.exit_code = j.at("exit_code").get<int>();
  r.wall_s = j.at("wall_s").get<double>();
  r.worker = j.at("worker").get<std::string>();
  return r;
}

SweepCaseResult readSweepCaseRecord(const SweepFile& sweep, size_t index,
                                    const SweepLayout& layout) {
  SweepCaseResult r;
  try {
    r = sweepCaseFromRecordJson(
        nlohmann::json::parse(readText(recordPath(layout, sweep.cases[index].id))));
  } catch (const nlohmann::json::exception& e) {
    r = SweepCaseResult{};
    r.status = "failed";
    r.reason =
        "unreadable record " + recordPath(layout, sweep.cases[index].id).string() + ": " + e.what();
  }
  r.id = sweep.cases[index].id;
  fillMetrics(sweep, layout, r);
  return r;
}

SweepTally::SweepTally(const SweepFile& sweep, const SweepLayout& layout,
                       const std::vector<size_t>& todo,
                       std::function<void(size_t, size_t)> progress)
    : results_(sweep.cases.size()), progress_(std::move(progress)) {
  const std::set<size_t> pending(todo.begin(), todo.end());
  for (size_t i = 0; i < sweep.cases.size(); ++i) {
    if (pending.count(i)) continue;
    results_[i] = readSweepCaseRecord(sweep, i, layout);
    ++done_;
    failed_ += results_[i].status != "ok";
  }
}

void SweepTally::finished(size_t index, SweepCaseResult result) {
  failed_ += result.status != "ok";
  results_[index] = std::move(result);
  ++done_;
  if (progress_) progress_(done_, failed_);
}

std::vector<SweepCaseResult> runSweepLocally(const SweepFile& sweep, const SweepLayout& layout,
                                             const std::vector<size_t>& todo, int jobs,
                                             const std::function<void(size_t, size_t)>& progress) {
  SweepTally tally(sweep, layout, todo, progress);
  using Clock = std::chrono::steady_clock;
  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;
  size_t next = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < std::max(1, jobs)) {
      const size_t i = todo[next++];
      running[static_cast<pid_t>(startSweepCase(sweep, i, layout))] = {i, Clock::now()};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waiting for the sweep's cases: ") +
                               std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [i, start] = it->second;
    running.erase(it);
    tally.finished(i, finishSweepCase(sweep, i, layout, status,
                                      std::chrono::duration<double>(Clock::now() - start).count()));
  }
  return tally.take();
}

void writeSweepTable(const SweepFile& sweep, const std::vector<SweepCaseResult>& results,
                     const std::string& dir, const std::vector<std::string>& plots,
                     const std::vector<std::string>& plots_skipped) {
  std::set<std::string> columns;
  for (const SweepCaseResult& r : results) {
    for (auto it = r.metrics.begin(); it != r.metrics.end(); ++it) columns.insert(it.key());
  }
  for (const auto& [name, pointer] : sweep.metrics) columns.insert(name);

  std::ostringstream csv;
  csv << "id";
  for (const SweepAxis& a : sweep.axes) csv << "," << csvField(a.name);
  csv << ",status,reason";
  for (const std::string& c : columns) csv << "," << csvField(c);
  csv << "\n";
  nlohmann::json rows = nlohmann::json::array();
  for (size_t i = 0; i < results.size(); ++i) {
    const SweepCaseResult& r = results[i];
    csv << csvField(r.id);
    nlohmann::json axes = nlohmann::json::object();
    for (size_t k = 0; k < sweep.axes.size(); ++k) {
      csv << "," << csvField(sweep.cases[i].labels[k]);
      axes[sweep.axes[k].name] = sweep.cases[i].labels[k];
    }
    csv << "," << r.status << "," << csvField(r.reason);
    nlohmann::json values = nlohmann::json::object();
    for (const std::string& c : columns) {
      const nlohmann::json v = r.metrics.contains(c) ? r.metrics[c] : nlohmann::json();
      csv << "," << csvValue(v);
      values[c] = v;
    }
    csv << "\n";
    rows.push_back({{"id", r.id},
                    {"axes", axes},
                    {"status", r.status},
                    {"reason", r.reason},
                    {"exit_code", r.exit_code},
                    {"wall_s", r.wall_s},
                    {"worker", r.worker},
                    {"values", values}});
  }
  size_t failed = 0;
  for (const SweepCaseResult& r : results) failed += r.status != "ok";
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepAxis& a : sweep.axes)
    axes.push_back({{"name", a.name}, {"path", a.isAvatarAxis() ? "(avatar)" : a.path}});
  const nlohmann::json table = {
      {"name", sweep.name}, {"study", sweep.study},           {"scenario", sweep.scenario_path},
      {"axes", axes},       {"cases", results.size()},        {"failed", failed},
      {"plots", plots},     {"plots_skipped", plots_skipped}, {"rows", rows}};
  engine::writeFileAtomically((fs::path(dir) / "sweep.csv").string(), csv.str());
  engine::writeFileAtomically((fs::path(dir) / "sweep.json").string(), table.dump(2) + "\n");
}

}  // namespace dhsim::studies
