// The text format: whitespace-separated numbers, one record a line, and command-line values.
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/format.hpp"

namespace orient::io {

/// Blank lines and lines starting with '#' are skipped. With --columns groups (by
/// position), the other tokens pass through.
std::unique_ptr<Reader> make_text_reader(LineInput& in, const InputSpec& spec);
/// Numbers separated by single spaces; pass-through fields are not written.
std::unique_ptr<Writer> make_text_writer(Output& out, int precision);

/// Splits a command-line argument that may hold several values ("45,45,45", "0.75,",
/// "0 0 45", "[0.5, 0.5, 0.5, 0.5]", "[[0,-1,0],[1,0,0],[0,0,1]]": commas, spaces and
/// brackets separate) into numbers, appending them to `record` with their value numbers
/// as columns. A value is a number, or an angle as students write it, turned into `unit`
/// (the command's): degrees 45°, 45deg; multiples of pi, radians: pi/4, π/4, -pi/2,
/// 2*pi/3, 0.25pi (a number, a factor of pi, * and /, a sign: nothing else is evaluated).
/// `decimals`, when given, gets each value's digits after the point (0 for an expression).
void append_argument(Record& record, const std::string& arg, std::size_t& value_number,
                     AngleUnit unit = AngleUnit::degrees, std::vector<int>* decimals = nullptr);

/// "\"abc\"", shortened past 40 bytes: how a bad field is quoted in a message.
std::string shown(std::string_view field);

/// "not a number: \"0,966\"", and when the field looks like numbers written with a
/// decimal comma ("0,966", "966 0" from "0,966 0,259"), a word on that: decimal commas are
/// never guessed.
std::string not_a_number(std::string_view field);

}  // namespace orient::io
