// The one error the core throws: a value that is not a rotation.
#pragma once

#include <stdexcept>
#include <string>

namespace orient {

/// An input value that cannot be a rotation (a NaN, a zero quaternion, a reflection).
/// `value_index` is the 0-based position of the offending value in the record, or -1 when
/// the whole record is at fault; the I/O layer turns it into a column.
class InvalidValue : public std::runtime_error {
 public:
  explicit InvalidValue(const std::string& what, int value_index = -1)
      : std::runtime_error(what), value_index_(value_index) {}
  int value_index() const noexcept { return value_index_; }

 private:
  int value_index_;
};

/// The one rule of error positions: `e`, about values that stand from index `first` in a
/// record, as an error of the record: the value it names moved by `first`, or, when it
/// names none (a zero quaternion), the first of those values.
[[noreturn]] inline void rethrow_at(const InvalidValue& e, int first) {
  throw InvalidValue(e.what(), first + (e.value_index() < 0 ? 0 : e.value_index()));
}

}  // namespace orient
