// The files of a run: standard input and output, or files named by --input and --output,
// opened here and closed at the end of the run; and the promise that the output is never
// the input (SPEC.md, "Bad input").
#pragma once

#include <string>

namespace orient::cli {

/// Standard input or output, or a file opened by open() and closed by the destructor.
class Fd {
 public:
  explicit Fd(int standard) : fd_(standard) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd();
  /// Throws io::IoError when the file cannot be opened.
  void open(const std::string& path, int flags, const char* purpose);
  int get() const { return fd_; }

 private:
  int fd_;
  bool owned_ = false;
};

/// Writes `text` to the file `output_path` (created or truncated), or to standard output
/// when it is empty: the text a command writes of its own (check's verdict, identify's
/// list, help). Throws io::IoError when it cannot be written (a full disk: status 4),
/// io::BrokenPipe when nobody reads it.
void write_text(const std::string& output_path, const std::string& text);

/// Throws UsageError when the output (the file `output_path`, or standard output when it is
/// empty) is the same file as the open input `input_fd` (same device and inode, so hard
/// and symbolic links are caught), as `cat` refuses "input file is output file". Called
/// before the output is opened, so that nothing has been truncated.
void refuse_output_is_input(int input_fd, const std::string& input_name,
                            const std::string& output_path);

}  // namespace orient::cli
