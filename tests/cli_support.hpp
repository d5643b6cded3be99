#pragma once
// Running the ismc program from tests: exit code, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace ismc::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh temporary directory, removed when the object goes out of scope.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "ismc-test-XXXXXX").string();
    path = mkdtemp(tmpl.data());
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
    return file(name);
  }
};

inline CliResult run_cli(const std::string& args) {
  const char* bin = std::getenv("ISMC_BIN");
  CliResult r;
  TempDir tmp;
  const std::string cmd = std::string(bin ? bin : "ismc") + " " + args + " >" + tmp.file("out") +
                          " 2>" + tmp.file("err");
  const int status = std::system(cmd.c_str());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(tmp.file("out"));
  r.err = slurp(tmp.file("err"));
  return r;
}

// Start the ismc program in the background (stdout and stderr to files); returns its pid.
inline pid_t spawn_cli(const std::vector<std::string>& args, const std::string& out_file,
                       const std::string& err_file) {
  const char* bin = std::getenv("ISMC_BIN");
  std::vector<std::string> argv{bin ? bin : "ismc"};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen(out_file.c_str(), "w", stdout);
    std::freopen(err_file.c_str(), "w", stderr);
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    execvp(c[0], c.data());
    _exit(127);
  }
  return pid;
}

// Wait for a spawned program; its exit code (-1 if it did not exit normally).
inline int wait_cli(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A file of the repository by absolute path (tests run from the repository root), for files
// whose paths are taken relative to another file (e.g. a suite file's scenarios).
inline std::string repo_file(const std::string& relative) {
  return (std::filesystem::current_path() / relative).string();
}

}  // namespace ismc::test
