// The values given on the command line and to options: a record of numbers (angles such
// as pi/4 or 45 degrees), the values of --by or --reference, an axis, and how a computed
// vector is written.
#pragma once

#include <string>
#include <vector>

#include "core/pose.hpp"
#include "core/types.hpp"
#include "io/record.hpp"

namespace orient::cli {

/// An argument that is an option, not a value: "-x", "--bogus" (but not "-0.5", "-inf",
/// "-pi/2").
bool looks_like_option(const std::string& arg);

/// The values given on the command line as one record (columns: value numbers), angles
/// such as pi/4 or 45° in `unit`. Throws UsageError for an option among them,
/// io::InputError for a non-number.
io::Record command_line_record(const std::vector<std::string>& args, AngleUnit unit = AngleUnit::degrees);

/// For a wrong count of command-line values: a hint when an argument such as 0,966 looks
/// like one value written with a decimal comma (never guessed); empty otherwise.
std::string decimal_comma_hint(const std::vector<std::string>& args);

/// A computed vector as it is written: each component cleaned at its own scale (the
/// magnitude of the terms that made it) when `clean`, an exact copy never (Traced). The
/// commands that compute points and translations clean them so, and give them exact
/// scales for the sink: a value of an exact operation (an identity, a quarter turn's
/// permutation, a copy) is written as given.
Vec3 written(const Traced& v, bool clean);

/// Parses values given to an option such as --left or --by ("0.9 0.4 0 0" or "0.9,0.4,0,0").
std::vector<double> parse_values(const std::string& flag, const std::string& text);

/// An axis given to an option (swing-twist's --axis, lookat's --forward-axis): x, y or z
/// with an optional sign, or when `vectors` three numbers ("0 0 1", 0,0,1), made a unit
/// vector. Throws UsageError naming `flag` for anything else or a vector of no direction.
Vec3 parse_axis(const std::string& flag, const std::string& text, bool vectors);

}  // namespace orient::cli
