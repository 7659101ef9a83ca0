#include "cli/slurm_client.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <sstream>
#include <thread>

namespace crackfx::cli {

int runProgram(const std::vector<std::string>& argv, std::string* output) {
  output->clear();
  int fds[2];
  if (argv.empty() || ::pipe(fds) != 0) return 127;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return 127;
  }
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    std::vector<char*> args;
    for (const std::string& word : argv) args.push_back(const_cast<char*>(word.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    output->append(buffer, std::size_t(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

// Slurm's tools print a reason over several lines; an error is one line.
std::string oneLine(const std::string& text) {
  std::string line;
  std::istringstream lines(text);
  for (std::string part; std::getline(lines, part);) {
    part = trimmed(part);
    if (!part.empty()) line += (line.empty() ? "" : " / ") + part;
  }
  return line;
}

Status slurmFailed(const std::string& tool, int status, const std::string& output) {
  if (status == 127) {
    return Status::error(tool + " could not be run: run this on a Slurm submit host (with " + tool +
                         " on the PATH), or print the job scripts with --dry-run");
  }
  return Status::error(tool + " failed (exit status " + std::to_string(status) +
                       "): " + oneLine(trimmed(output)) +
                       "; check that Slurm answers on this host (sinfo) and the farm options, "
                       "or print the job scripts with --dry-run");
}

}  // namespace

Status submitJob(const std::vector<std::string>& options, const std::string& script,
                 std::string* jobId) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(script);
  std::string output;
  const int status = runProgram(argv, &output);
  if (status != 0) return slurmFailed("sbatch", status, output);
  // --parsable prints "ID" or "ID;CLUSTER" on the last line, after any warnings.
  std::string last = trimmed(output);
  const auto newline = last.rfind('\n');
  if (newline != std::string::npos) last = last.substr(newline + 1);
  last = last.substr(0, last.find(';'));
  if (last.empty() || last.find_first_not_of("0123456789") != std::string::npos) {
    return Status::error("sbatch printed no job id: " + trimmed(output));
  }
  *jobId = last;
  return Status::success();
}

Status queuedTasks(const std::string& name, std::set<int>* indices) {
  indices->clear();
  std::string output;
  // One line per array task (-r), "N/A" for a job that is not an array.
  const int status = runProgram({"squeue", "-h", "-r", "-n", name, "-t",
                                 "PENDING,RUNNING,CONFIGURING,COMPLETING,REQUEUED,"
                                 "RESIZING,SUSPENDED",
                                 "-o", "%K"},
                                &output);
  if (status != 0) return slurmFailed("squeue", status, output);
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    line = trimmed(line);
    if (line.empty()) continue;
    char* end = nullptr;
    const long index = std::strtol(line.c_str(), &end, 10);
    indices->insert(end != line.c_str() && *end == '\0' ? int(index) : -1);
  }
  return Status::success();
}

Status waitForJobs(const std::vector<std::string>& jobIds) {
  std::string list;
  for (const std::string& id : jobIds) list += (list.empty() ? "" : ",") + id;
  for (int failures = 0;;) {
    std::string output;
    const int status = runProgram({"squeue", "-h", "-j", list, "-o", "%i"}, &output);
    // Ended jobs are not listed; squeue refuses ids whose records are gone (all ended).
    if (status == 0 && trimmed(output).empty()) return Status::success();
    if (status != 0 && output.find("Invalid job id") != std::string::npos) {
      return Status::success();
    }
    if (status != 0 && ++failures >= 40) return slurmFailed("squeue", status, output);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
}

}  // namespace crackfx::cli
