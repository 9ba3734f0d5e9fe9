// Bytes from memory in pieces of a chosen size, as a pipe or a slow disk gives them: the
// readers must give the same records however the bytes arrive (tests/io, tests/fuzz).
#pragma once

#include <algorithm>
#include <string>
#include <string_view>

#include "io/source.hpp"

namespace orient::test {

/// Bytes from memory, at most `chunk` at a time.
class ChunkSource : public io::ByteSource {
 public:
  ChunkSource(std::string_view data, std::size_t chunk) : data_(data), chunk_(chunk) {}
  std::size_t read(char* buf, std::size_t n) override {
    const std::size_t k = std::min({n, chunk_, data_.size() - at_});
    data_.copy(buf, k, at_);
    at_ += k;
    return k;
  }

 private:
  std::string data_;
  std::size_t chunk_;
  std::size_t at_ = 0;
};

}  // namespace orient::test
