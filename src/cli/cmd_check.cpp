// check and identify: is an answer the expected rotation, and if not, which convention
// mix-up explains it; which flags make an answer out of an input.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "cli/explain.hpp"
#include "cli/files.hpp"
#include "core/diagnose.hpp"
#include "core/errors.hpp"
#include "core/libm.hpp"
#include "core/pose.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::cli {

namespace {

struct CheckOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  Rep given = Rep::quat;  // default: the --from
  double tolerance = -1;  // degrees; < 0: the command's default
  double distance_tolerance = kCheckToleranceDistance;  // --pose: of the translations
};

std::string fixed(double v, int digits) {
  std::string s;
  io::append_number(s, v, digits);
  return s;
}

// Where the first rotation's values end in n values holding two rotations.
std::size_t split_point(Rep a, Rep b, std::size_t n, const Convention& conv) {
  for (std::size_t c : value_counts(a, conv)) {
    if (c < n && takes_count(b, n - c, conv)) return c;
  }
  return 0;
}

// The values of the command line, and the most digits after a point of each side's.
struct Args {
  io::Record rec;
  int decimals[2] = {0, 0};
};

Args parse_args(const std::vector<std::string>& args, Rep a, Rep b, const Convention& conv) {
  Args out;
  std::size_t value_number = 0;
  std::vector<int> decimals;
  for (const std::string& arg : io::join_units(args)) {
    if (looks_like_option(arg)) throw UsageError("unknown option " + arg);
    io::append_argument(out.rec, arg, value_number, conv.unit, &decimals);
  }
  const std::size_t n = out.rec.values.size();
  const std::size_t split = split_point(a, b, n, conv);
  if (split == 0) {
    Convention shown;  // the default conventions, with --pose if given
    shown.pose = conv.pose;
    throw UsageError("expected " + describe_values(a, shown) + " then " +
                     describe_values(b, shown) + ", found " + std::to_string(n) + " values" +
                     decimal_comma_hint(args));
  }
  for (std::size_t k = 0; k < decimals.size(); ++k) {
    int& side = out.decimals[k < split ? 0 : 1];
    side = std::max(side, decimals[k]);
  }
  return out;
}

Pose decode_or_throw(Rep rep, std::span<const double> v, const Convention& conv, std::size_t offset) {
  Notes notes;
  try {
    return decode_pose(rep, v, conv, notes);
  } catch (const InvalidValue& e) {
    throw io::InputError({"command line", 0, offset + static_cast<std::size_t>(std::max(0, e.value_index())) + 1},
                         e.what());
  }
}

// Answers rounded to at most this many places are judged to their places.
constexpr int kRoundedPlaces = 6;

// v to `digits` places, trailing zeros dropped, never -0.
std::string fixed_trimmed(double v, int digits) {
  std::string n = fixed(v, digits);
  while (n.find('.') != std::string::npos && (n.back() == '0' || n.back() == '.')) n.pop_back();
  return n == "-0" ? "0" : n;
}

// The expected values shown beside a rounded answer: to its places, at least 4.
std::string expected_values(const std::vector<double>& e, int places) {
  std::string s;
  for (double x : e) s += (s.empty() ? "" : " ") + fixed_trimmed(x, std::max(4, places));
  return s;
}

// What the answer should have been, in its representation and conventions.
std::string expected_line(Rep given_rep, std::span<const double> expected, Rep expected_rep, const Convention& conv) {
  Notes notes;
  const UnitQuat want = decode(expected_rep, expected, conv, notes);
  std::vector<double> v;
  encode(given_rep, want, conv, v, notes);
  const std::string as = !info(given_rep).matrix ? describe_values(given_rep, conv)
                        : conv.column_major ? "the matrix column by column"
                                            : "the matrix row by row";
  std::string s = "expected, as " + as + ":";
  for (double x : v) {
    std::string n = fixed(x, 4);
    while (n.find('.') != std::string::npos && (n.back() == '0' || n.back() == '.')) n.pop_back();
    if (n == "-0") n = "0";
    s += " " + n;
  }
  return s + "\n";
}

// The verdict on values given on the command line, as text; `status` gets the exit status.
std::string command_line_verdict(const CheckOptions& o, const std::vector<std::string>& args, int& status) {
  const Convention conv = o.common.convention();
  const double tol = o.tolerance >= 0 ? o.tolerance : kCheckToleranceDegrees;
  const double dtol = o.distance_tolerance;
  auto verdict_of = [&](std::span<const double> expected, std::span<const double> given) {
    return conv.pose ? judge_pose(o.from, expected, o.given, given, conv, tol, dtol)
                     : judge(o.from, expected, o.given, given, conv, tol);
  };
  {
    const Args a = parse_args(args, o.from, o.given, conv);
    const std::span<const double> v = a.rec.values;
    const std::size_t split = split_point(o.from, o.given, v.size(), conv);
    decode_or_throw(o.from, v.first(split), conv, 0);  // a question that is no rotation
    // An answer that is no rotation is a wrong answer, not invalid input.
    const double rounding = a.decimals[1] > 0 ? 0.5 * libm::ten_to_minus(a.decimals[1]) : 0;
    const std::optional<std::string> not_rotation =
        conv.pose ? std::nullopt : not_a_rotation(o.given, v.subspan(split), conv, rounding);
    if (!not_rotation) decode_or_throw(o.given, v.subspan(split), conv, split);
    Verdict verdict = verdict_of(v.first(split), v.subspan(split));
    const std::string what = conv.pose ? "pose" : "rotation";
    // An answer rounded to a few places (1 to 6, from a question given exactly) is judged
    // to its places (judge_rounded); one given to full precision, by --tolerance.
    const int places = a.decimals[1];
    const bool rounded = !conv.pose && o.tolerance < 0 && places >= 1 && places <= kRoundedPlaces &&
                         (a.decimals[0] == 0 || a.decimals[0] > kRoundedPlaces);
    if (rounded) {
      Notes notes;
      const UnitQuat want = decode(o.from, v.first(split), conv, notes);
      const RoundingVerdict r = judge_rounded(o.given, v.subspan(split), places, want, conv);
      const std::string decimals = std::to_string(places) + (places == 1 ? " decimal" : " decimals");
      const std::string shown = expected_values(r.expected, places);
      if (r.right) {
        status = kSuccess;
        return "right to the " + decimals + " given (expected " + shown + ")\n";
      }
      verdict.same = false;
      if (r.wrong.size() == 1) {  // one value off: named, before any projection absorbs it
        const std::size_t k = r.wrong.front();
        const std::vector<std::string> names = field_names(o.given, conv, v.size() - split);
        status = kMismatch;
        const bool reading = !verdict.mistake.empty() && verdict.mistake_degrees >= 0;  // (a convention's, not this slip)
        return "wrong: " + names[k] + " is " + fixed_trimmed(v[split + k], places) + ", expected " +
               fixed_trimmed(r.expected[k], places) + " to " + decimals + "\n" +
               (not_rotation ? "(so the answer is " + *not_rotation + ")\n" : "") +
               (reading ? "likely mistake: " + verdict.mistake + "\n" : "") + "expected: " + shown + "\n";
      }
    }
    const std::string apart = conv.pose ? fixed(verdict.degrees, 4) + " degrees and " + fixed(verdict.distance, 4) +
                                              " apart (tolerances " + fixed(tol, 4) + " degrees, " + fixed(dtol, 4) + ")\n"
                                        : fixed(verdict.degrees, 4) + " degrees apart (tolerance " + fixed(tol, 4) + ")\n";
    std::string out;
    if (not_rotation) {
      out = "wrong answer: " + *not_rotation + "\n";
      if (verdict.degrees < 180 || verdict.same) {  // (a reflection has no nearest rotation)
        out += std::string(info(o.given).constraint == Constraint::unit_norm ? "normalised" : "replaced by the nearest rotation") +
               ", it would be " + (verdict.same ? "the expected rotation (" : "") + fixed(verdict.degrees, 4) +
               (verdict.same ? " degrees apart)\n" : " degrees from the expected\n");
      }
      verdict.same = false;
      if (!verdict.mistake.empty()) out += "likely mistake: " + verdict.mistake + "\n";
    } else if (verdict.same) {
      out = "same " + what + ": " + apart;
    } else {
      out = "different " + what + "s: " + apart;
      if (conv.pose && verdict.mistake.empty() && verdict.degrees <= tol) {
        out += "the rotations agree; the translations differ\n";
      } else if (!verdict.mistake.empty()) {
        out += "likely mistake: " + verdict.mistake +
               (verdict.mistake_degrees >= 0 ? " (read so, " + fixed(verdict.mistake_degrees, 4) + " degrees apart)" : "") +
               "\n";
      } else {
        const double bound = rounding_degrees(o.given, a.decimals[1], conv) +
                             rounding_degrees(o.from, a.decimals[0], conv);
        if (verdict.degrees <= bound) {
          out += "consistent with the rounding of the values given (up to " + fixed(bound, 4) +
                 " degrees): try --tolerance " + fixed(bound, 2) + "\n";
        } else {
          out += "no single convention mistake explains it\n";
        }
      }
    }
    if (!conv.pose) out += expected_line(o.given, v.first(split), o.from, conv);
    status = verdict.same ? kSuccess : kMismatch;
    return out;
  }
}

int run_check(const CheckOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const double tol = o.tolerance >= 0 ? o.tolerance : kCheckToleranceDegrees;
  const double dtol = o.distance_tolerance;
  if (dtol < 0) throw UsageError("--distance-tolerance " + fixed(dtol, 6) + ": must be 0 or more");
  auto verdict_of = [&](std::span<const double> expected, std::span<const double> given) {
    return conv.pose ? judge_pose(o.from, expected, o.given, given, conv, tol, dtol)
                     : judge(o.from, expected, o.given, given, conv, tol);
  };
  if (!args.empty()) {
    int status = kSuccess;
    std::string text = command_line_verdict(o, args, status);
    if (o.common.explain) {  // both rotations as quaternions, the angle, then the verdict
      const Args a = parse_args(args, o.from, o.given, conv);
      const std::size_t split = split_point(o.from, o.given, a.rec.values.size(), conv);
      text = explain_check(o.from, o.given, {o.common, conv, conv}, a.rec.values, split) + text;
    }
    write_text(o.common.output, text);
    return status;
  }
  if (o.common.explain) throw UsageError("explain shows the steps for values given on the command line");

  // A stream: each record holds the expected rotation, then the given one.
  std::atomic<bool> all_same = true;  // (records are judged on several threads under --threads)
  Flow flow;
  flow.accepts = [&](std::size_t n, bool) { return split_point(o.from, o.given, n, conv) != 0; };
  flow.expects = describe_values(o.from, conv) + " then " + describe_values(o.given, conv);
  // A record function with its own buffers (one per thread under --threads).
  auto make = [&]() -> Flow::Record {
    return [&, result = io::Record(), values = std::vector<double>()](const io::Record& in, Sink& out, Notes& notes) mutable {
      const std::span<const double> v = in.values;
      const std::size_t split = split_point(o.from, o.given, v.size(), conv);
      decode_pose(o.from, v.first(split), conv, notes);  // (a rotation without --pose)
      // An answer that is no rotation (within 3-decimal rounding) is a wrong answer.
      const std::optional<std::string> not_rotation =
          conv.pose ? std::nullopt : not_a_rotation(o.given, v.subspan(split), conv, 0.0005);
      try {
        Notes given_notes;
        if (!not_rotation) decode_pose(o.given, v.subspan(split), conv, given_notes);
      } catch (const InvalidValue& e) {
        rethrow_at(e, static_cast<int>(split));
      }
      Verdict verdict = verdict_of(v.first(split), v.subspan(split));
      if (not_rotation) {
        verdict.same = false;
        verdict.mistake = "wrong answer: " + *not_rotation + (verdict.mistake.empty() ? "" : "; " + verdict.mistake);
      }
      if (!verdict.same) all_same = false;
      if (conv.pose) {
        values = {verdict.degrees, verdict.distance, verdict.same ? 1.0 : 0.0};
      } else {
        values = {verdict.degrees, verdict.same ? 1.0 : 0.0};
      }
      result = in;
      if (in.layout != nullptr) {
        result.passthrough.push_back({"mistake", verdict.mistake, io::Field::Kind::text});
      }
      out.emit(result, values);
    };
  };
  flow.record = make();
  flow.per_thread = make;
  // Named records: expected_w ... then given_w ...; the result is degrees, same, mistake.
  const std::vector<std::string> result_names = conv.pose ? std::vector<std::string>{"degrees", "distance", "same"}
                                                     : std::vector<std::string>{"degrees", "same"};
  for (std::size_t ce : value_counts(o.from, conv)) {
    for (std::size_t cg : value_counts(o.given, conv)) {
      io::Family expected{{{}}, io::Family::Role::rotation, false}, answer = expected;
      for (const std::string& f : field_names(o.from, conv, ce)) expected.forms[0].push_back("expected_" + f);
      for (const std::string& f : field_names(o.given, conv, cg)) answer.forms[0].push_back("given_" + f);
      flow.layouts.push_back(io::Layout::flat({expected, answer}, {io::OutNames{{result_names}, -1}}));
    }
  }
  // degrees, (distance,) same: an angle, a length, a flag.
  flow.scales = {Scale{Scale::Kind::fixed, 180.0}};
  if (conv.pose) flow.scales.push_back(Scale{Scale::Kind::own, 0.0});
  flow.scales.push_back(Scale{});
  const int status = run_flow(o.common, args, flow);
  return status != kSuccess ? status : (all_same ? kSuccess : kMismatch);
}

int run_identify(const CheckOptions& o, const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("identify takes the input's values, then the answer's");
  Convention plain;  // every interpretation is tried: only --pose is taken from the flags
  plain.pose = o.common.pose;
  const Args a = parse_args(args, o.from, o.given, plain);
  const std::span<const double> v = a.rec.values;
  const std::size_t split = split_point(o.from, o.given, v.size(), plain);
  const double rounding = rounding_degrees(o.from, a.decimals[0], plain) +
                          rounding_degrees(o.given, a.decimals[1], plain);
  const double tol = o.tolerance >= 0 ? o.tolerance : std::max(kCheckToleranceDegrees, rounding);
  const double dtol = o.distance_tolerance;
  const std::vector<Interpretation> found =
      identify(o.from, v.first(split), o.given, v.subspan(split), tol, plain.pose, dtol);
  auto line = [&](const Interpretation& i) {
    std::string s = i.flags.empty() ? "(the default conventions)" : i.flags;
    if (i.inverse) s += plain.pose ? ", and the answer is the inverse pose" : ", and the answer is the inverse (conjugate)";
    return s + ": " + fixed(i.degrees, 4) + " degrees" + (plain.pose ? " and " + fixed(i.distance, 4) : "") + " apart\n";
  };
  std::string out;
  if (found.empty()) {
    const std::vector<Interpretation> all =
        identify(o.from, v.first(split), o.given, v.subspan(split), 180, plain.pose, 1e300);
    out = "no interpretation reproduces the answer within " + fixed(tol, 4) + " degrees" +
          (plain.pose ? " and " + fixed(dtol, 4) : "") + "\n";
    if (!all.empty()) out += "closest: " + line(all.front());
    write_text(o.common.output, out);
    return kMismatch;
  }
  out = "interpretations that reproduce the answer within " + fixed(tol, 4) + " degrees" +
        (plain.pose ? " and " + fixed(dtol, 4) : "") +
        (o.tolerance < 0 && rounding > kCheckToleranceDegrees ? " (the rounding of the values given)" : "") +
        ", best first:\n";
  for (const Interpretation& i : found) out += line(i);
  write_text(o.common.output, out);
  return kSuccess;
}

CLI::Option* add_given(CLI::App& cmd, CheckOptions& o) {
  add_rep_option(cmd, "--from", o.from, "Representation of the first rotation (default quat)");
  CLI::Option* given = add_rep_option(cmd, "--given", o.given,
                                      "Representation of the answer (default: the --from)");
  cmd.add_option("--tolerance", o.tolerance, "Degrees within which two rotations are the same")->type_name("DEG");
  cmd.add_option("--distance-tolerance", o.distance_tolerance,
                 "With --pose: how far apart two translations may be (default 0.002: 3 decimals)")
      ->type_name("D");
  return given;
}

}  // namespace

void setup_check(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Is an answer the expected rotation? If not, which convention mix-up explains it");
  cmd->allow_extras();
  CLI::Option* given = add_given(*cmd, *opts);
  add_options(*cmd, opts->common, kConventions | kPose | kRecordsIn | kRecordsOut | kErrors | kStrict | kTextOut);
  cmd->footer(
      "Values: the expected rotation (as --from), then the answer (as --given). Status 0 when\n"
      "they are the same rotation within --tolerance degrees (default 0.15: answers rounded\n"
      "to 3 decimals pass), 1 when not, with the likely mistake: a transposed matrix, the\n"
      "inverse, scalar-last read as scalar-first, degrees read as radians, another Euler\n"
      "sequence, intrinsic and extrinsic swapped, angles in reverse order; or a slip: one\n"
      "value's sign, two values swapped, a row's or column's signs, one value wrong. An\n"
      "answer that is no rotation (|q| = 2, a reflection) is wrong (1), and every verdict\n"
      "shows the expected value in the answer's representation. In a stream, each\n"
      "record holds both and gets a result record: degrees apart, same (1 or 0), and for\n"
      "named records the mistake (fields expected_w ... then given_w ...).\n\n"
      "Example (the answer is the transposed matrix):\n"
      "  $ orient check --from euler --given mat 0 0 90  0 1 0 -1 0 0 0 0 1\n"
      "  different rotations: 180.0000 degrees apart (tolerance 0.1500)\n"
      "  likely mistake: the matrix transposed: row-vector (P' = P M) versus column-vector "
      "(p' = M p) convention, or column-major (OpenGL) memory order; or the inverse "
      "(conjugate) of the rotation (read so, 0.0000 degrees apart)\n"
      "  expected, as the matrix row by row: 0 -1 0 1 0 0 0 0 1\n");
  cmd->callback([cmd, opts, given, &ctx] {
    if (given->count() == 0) opts->given = opts->from;
    opts->common.explain = ctx.explain;
    ctx.status = run_check(*opts, command_values(*cmd));
  });
}

void setup_identify(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "identify", "Which conventions turn an input into an answer? Every interpretation tried");
  cmd->allow_extras();
  CLI::Option* given = add_given(*cmd, *opts);
  add_options(*cmd, opts->common, kPose | kTextOut);
  cmd->footer(
      "Values: the input (as --from), then the answer (as --given). Every interpretation of\n"
      "both is tried (24 Euler conventions, degrees and radians, both quaternion orders,\n"
      "transposed and column-major matrices, the answer as the inverse), and each that\n"
      "reproduces the answer is listed, best first, as the flags that do it. The default\n"
      "tolerance is the rounding of the values given (at least 0.15 degrees). Status 0 when\n"
      "one matches, 1 when none.\n\n"
      "Example (the lecture's airplane: the printed quaternion from the printed matrix):\n"
      "  $ orient identify --from mat --given quat 0.55 0.82 0.06 -0.43 0.22 0.87 0.71 "
      "-0.51 0.48  -0.46 -0.21 -0.41 0.75\n"
      "  interpretations that reproduce the answer within 1.7536 degrees (the rounding of "
      "the values given), best first:\n"
      "  --scalar-last: 1.0439 degrees apart\n");
  cmd->callback([cmd, opts, given, &ctx] {
    if (given->count() == 0) opts->given = opts->from;
    ctx.status = run_identify(*opts, command_values(*cmd));
  });
}

}  // namespace orient::cli
