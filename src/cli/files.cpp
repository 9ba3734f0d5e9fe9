#include "cli/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "cli/errors.hpp"
#include "io/errors.hpp"
#include "io/output.hpp"

namespace orient::cli {

Fd::~Fd() {
  if (owned_) ::close(fd_);
}

void Fd::open(const std::string& path, int flags, const char* purpose) {
  fd_ = ::open(path.c_str(), flags | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    throw io::IoError("cannot open " + path + " for " + purpose + ": " + std::strerror(errno));
  }
  owned_ = true;
}

void write_text(const std::string& output_path, const std::string& text) {
  Fd fd(STDOUT_FILENO);
  if (!output_path.empty()) fd.open(output_path, O_WRONLY | O_CREAT | O_TRUNC, "writing");
  io::Output out(fd.get(), false);
  out.buffer() = text;
  out.flush();
}

void refuse_output_is_input(int input_fd, const std::string& input_name,
                            const std::string& output_path) {
  struct stat in {};
  if (::fstat(input_fd, &in) != 0 || !S_ISREG(in.st_mode)) return;  // a pipe, a terminal
  struct stat out {};
  const bool named = !output_path.empty();
  const int got = named ? ::stat(output_path.c_str(), &out) : ::fstat(STDOUT_FILENO, &out);
  if (got != 0 || in.st_dev != out.st_dev || in.st_ino != out.st_ino) return;
  const std::string output = named ? "--output " + output_path : "standard output";
  throw UsageError(output + " is the input file (" + input_name +
                   "): refusing to overwrite what is being read");
}

}  // namespace orient::cli
