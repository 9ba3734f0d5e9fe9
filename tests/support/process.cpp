#include "support/process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/number.hpp"

namespace orient::test {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

Result run_argv(const std::vector<std::string>& argv, const std::string& input) {
  char dir_template[] = "/tmp/orient-test-XXXXXX";
  const char* dir = mkdtemp(dir_template);
  if (dir == nullptr) throw std::runtime_error("mkdtemp failed");
  const std::string base(dir);
  const std::string in = base + "/in", out = base + "/out", err = base + "/err";
  std::ofstream(in, std::ios::binary) << input;

  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fi = open(in.c_str(), O_RDONLY);
    const int fo = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int fe = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(fi, 0);
    dup2(fo, 1);
    dup2(fe, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  Result r;
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(in.c_str());
  std::remove(out.c_str());
  std::remove(err.c_str());
  rmdir(dir);
  return r;
}

}  // namespace

Result run_orient(const std::vector<std::string>& args, const std::string& input) {
  std::vector<std::string> argv = {ORIENT_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_argv(argv, input);
}

Result run_shell(const std::string& script, const std::string& input) {
  setenv("ORIENT", ORIENT_BINARY, 1);
  return run_argv({"/bin/sh", "-c", script}, input);
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::string field;
  auto flush = [&] {
    if (field.empty()) return;
    const auto n = io::parse_number(field);
    if (!n) throw std::runtime_error("not a number in output: " + field);
    v.push_back(*n);
    field.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == ',' || c == '\n' || c == '\t' || c == '\r') {
      flush();
    } else {
      field += c;
    }
  }
  flush();
  return v;
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream ss(text);
  std::vector<std::string> w;
  for (std::string s; ss >> s;) w.push_back(s);
  return w;
}

}  // namespace orient::test
