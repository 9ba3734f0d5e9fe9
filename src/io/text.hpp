// The text format: whitespace-separated numbers, one record a line, and command-line values.
#pragma once

#include <optional>
#include <string>
#include <string_view>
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

/// A number as students write it, in `unit` (the command's): a number; degrees 45°,
/// 45deg, 45 deg; radians 1.5rad; a multiple of pi, radians (pi/4, π/4, -pi/2, 2*pi/3,
/// 0.25pi); one square root (sqrt(2)/2, √3/2, 1/sqrt(2), -sqrt(3)/2): a sign, then
/// factors joined by * and / (a number, pi, one root of a number), then a unit. c pi is
/// c 180 degrees exactly. nullopt for anything else (nothing else is evaluated).
std::optional<double> parse_value(std::string_view text, AngleUnit unit);

/// Command-line arguments with a unit given as an argument of its own joined to the value
/// before it: {"45", "deg", "0"} is {"45 deg", "0"}.
std::vector<std::string> join_units(const std::vector<std::string>& args);

/// For a value `v` read from `field`: "too large for a double: \"1e400\"" when a decimal
/// beyond the doubles' range read as infinity (not the word inf); empty otherwise.
std::string out_of_range(std::string_view field, double v);

/// "\"abc\"", shortened past 40 bytes: how a bad field is quoted in a message.
std::string shown(std::string_view field);

/// "not a number: \"0,966\"", and when the field looks like numbers written with a
/// decimal comma ("0,966", "966 0" from "0,966 0,259"), a word on that: decimal commas are
/// never guessed.
std::string not_a_number(std::string_view field);

}  // namespace orient::io
