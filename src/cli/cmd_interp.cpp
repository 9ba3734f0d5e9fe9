// interp: keyframe interpolation and resampling. `orient interp A B --at T,...` between
// two rotations, or a stream of keyframes (a time, then a rotation) resampled --at given
// times, every --dt, or in --steps per segment, by slerp, nlerp, the lecture's Euler
// method, or a squad spline. Holds a window of four keyframes, never the stream.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "cli/explain.hpp"
#include "core/continuity.hpp"
#include "core/errors.hpp"
#include "core/interpolate.hpp"
#include "core/keyframes.hpp"
#include "core/pose.hpp"
#include "core/quaternion.hpp"
#include "core/rational.hpp"
#include "io/number.hpp"

namespace orient::cli {

namespace {

using Method = InterpMethod;

struct InterpOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  Rep to = Rep::quat;  // default: the --from
  std::string at;
  std::string dt, fps;        // --dt, --fps: decimals or fractions p/q
  std::string start, end;     // --start, --end: the grid's (default: the keyframes')
  std::string time_column;    // --time-column: the time's name or 1-based position
  std::vector<std::string> lerp;  // --lerp: other fields interpolated with the rotation
  int steps = 0;
  bool steps_given = false;  // (--steps 0 is an error of its own, not "no --steps")
  Method method = Method::slerp;
  bool extrapolate = false;
};

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

std::string num(double v) {
  std::string s;
  io::append_number(s, v);
  return s;
}

// The times to sample: the --at list in its order (never decreasing), or a grid: sample
// k at start + k dt, exactly (rational) and rounded once, from --start (default the first
// keyframe) to --end (default the last keyframe).
class Times {
 public:
  explicit Times(std::vector<double> at) : at_(std::move(at)) {}
  Times(Rational dt, double rounding, std::optional<Rational> start, std::optional<Rational> end)
      : grid_(true), dt_(dt), rounding_(rounding), start_(start), end_(end) {}

  bool grid() const { return grid_; }
  bool bounded() const { return end_.has_value(); }  // a grid with --end
  /// The first keyframe's time: the grid's start unless --start gave one.
  void first_keyframe(double t0) {
    if (grid_ && !start_) start_ = rational_of(t0).value_or(Rational{});
    next_ = 0;
    cache();
  }
  bool empty() const { return grid_ ? (end_ && less(*end_, now_exact_)) : next_ >= at_.size(); }
  double peek() const { return grid_ ? now_ : at_[next_]; }
  void pop() {
    ++next_;
    if (grid_) cache();
  }
  /// How far sample `peek()` may be from a keyframe and still be it: the rounding of a
  /// --dt given as a decimal times the number of steps (0 for fractions and --fps), and
  /// less than half a step, so that only the grid's nearest sample can be the keyframe.
  double slack() const { return std::min(static_cast<double>(next_) * rounding_, 0.499 * to_double(dt_)); }

 private:
  void cache() {
    if (!grid_ || !start_) return;
    const std::optional<Rational> t = add_multiple(*start_, static_cast<long long>(next_), dt_);
    if (!t) throw InvalidValue("the sampling grid runs past exact arithmetic at sample " + std::to_string(next_));
    now_exact_ = *t;
    now_ = to_double(*t);
  }

  std::vector<double> at_;
  bool grid_ = false;
  Rational dt_;
  double rounding_ = 0;
  std::optional<Rational> start_, end_;
  Rational now_exact_;
  double now_ = 0;
  std::size_t next_ = 0;
};

class Interpolator {
 public:
  Interpolator(const InterpOptions& o, const Convention& conv, const Convention& to, Times times)
      : o_(o), conv_(conv), to_(to), times_(std::move(times)) {
    if (o.common.continuous) continuity_.emplace(o.to, to);
  }

  void add(double t, const Pose& p, const Vec3* given_angles, std::span<const double> extra,
           const io::Record& shape, Sink& out) {
    const Quat& q = p.q;
    if (!std::isfinite(t)) throw InvalidValue("not a finite time: " + num(t), 0);
    if (!window_.empty() && !(t > window_.back().t)) {
      throw InvalidValue("times must strictly increase: " + num(t) + " after " +
                         num(window_.back().t), 0);
    }
    Keyframe k{t, q, q, given_angles != nullptr ? *given_angles : in_unit(quat_to_euler(conv_.order, q).angles), p.t,
          std::vector<double>(extra.begin(), extra.end())};
    if (!window_.empty() && glm::dot(window_.back().aligned, q) < 0) k.aligned = -q;
    if (window_.empty()) {
      times_.first_keyframe(t);
      first_t_ = t;
    }
    // (A --columns group names its fields in its own layout.)
    layout_ = shape.layout != nullptr ? shape.layout : shape.groups.empty() ? nullptr : shape.groups.front().layout;
    window_.push_back(k);
    const std::size_t n = window_.size();
    if (n >= 3) segment(n - 3, /*last=*/false, out);  // its far tangent needs the next key
    if (n == 4) window_.erase(window_.begin());
  }

  void finish(Sink& out) {
    const std::size_t n = window_.size();
    if (n == 0) return;
    if (n == 1) {
      single(out);
      return;
    }
    segment(n - 2, /*last=*/true, out);
  }

 private:
  // Samples of the segment from window_[i] to window_[i + 1].
  void segment(std::size_t i, bool last, Sink& out) {
    const Segment seg(window_, i, o_.method, conv_.order, conv_.unit);
    const Keyframe& a = seg.a();
    const Keyframe& b = seg.b();
    const bool first = !started_;
    started_ = true;
    auto sample = [&](double t) {
      seg.extras(t, extra_);
      write(t, seg.rotation(t), seg.position(t), extra_, out, lerped(seg, t));
    };
    if (o_.steps > 0) {
      for (int m = 0; m < o_.steps; ++m) {
        if (m == 0) {
          write(a.t, a.given, a.pos, a.extra, out, given(a));
        } else {
          sample(a.t + (b.t - a.t) * m / o_.steps);
        }
      }
      if (last) write(b.t, b.given, b.pos, b.extra, out, given(b));
      return;
    }
    while (!times_.empty()) {
      double t = times_.peek();
      // A grid sample within the rounding of --dt of the last keyframe is that keyframe.
      const double slack = last && times_.grid() ? times_.slack() : 0;
      if (last && std::abs(t - b.t) <= slack) t = b.t;
      if (t < a.t && !(first && o_.extrapolate)) outside(t);
      if (!last && t >= b.t) return;
      if (last && t > b.t) {
        if (times_.grid() && !times_.bounded()) return;  // the frame times end with the keyframes
        if (!o_.extrapolate) outside(t);
      }
      times_.pop();
      if (t == a.t) {
        write(t, a.given, a.pos, a.extra, out, given(a));
      } else if (t == b.t) {
        write(t, b.given, b.pos, b.extra, out, given(b));
      } else {
        sample(t);
      }
    }
  }

  // Euler keyframes written as Euler angles are written as given (190 stays 190), and
  // --method euler's and step's samples as Segment::angles says: never their round trip
  // through a rotation, which would wrap them.
  std::optional<Vec3> lerped(const Segment& seg, double t) const {
    if (o_.to != Rep::euler || (o_.method == Method::step && o_.from != Rep::euler)) return std::nullopt;
    return seg.angles(t);
  }
  std::optional<Vec3> given(const Keyframe& k) const {
    if (o_.from != Rep::euler || o_.to != Rep::euler) return std::nullopt;
    return k.angles;
  }
  Vec3 in_unit(const Vec3& radians) const {
    return conv_.unit == AngleUnit::degrees ? radians * (180 / kPi) : radians;
  }

  // One keyframe only: every sample is that rotation, at its time or extrapolated.
  void single(Sink& out) {
    const Keyframe& k = window_.front();
    if (o_.steps > 0) {
      write(k.t, k.given, k.pos, k.extra, out, given(k));
      return;
    }
    while (!times_.empty()) {
      const double t = times_.peek();
      if (t != k.t && !o_.extrapolate) outside(t);
      times_.pop();
      write(t, k.given, k.pos, k.extra, out, given(k));
      if (times_.grid() && !times_.bounded()) return;
    }
  }

  [[noreturn]] void outside(double t) const {
    throw InvalidValue("time " + num(t) + " is outside the keyframes, " + num(first_t_) +
                       " to " + num(window_.back().t) + " (--extrapolate continues the curve)");
  }

  void write(double t, const Quat& q, const Vec3& pos, const std::vector<double>& extra, Sink& out,
             std::optional<Vec3> angles = std::nullopt) {
    values_.clear();
    values_.push_back(t);
    Notes notes;
    encode_pose(o_.to, Pose{q, pos}, to_, values_, notes);
    if (angles && to_.order == conv_.order) {  // the angles themselves (input unit), last
      const double k = to_.unit == conv_.unit ? 1 : to_.unit == AngleUnit::degrees ? 180 / kPi : kPi / 180;
      const std::size_t base = values_.size() - 3;
      for (std::size_t n = 0; n < 3; ++n) {
        const std::size_t at = to_.xyz_angles ? static_cast<std::size_t>(to_.order.axes[n]) : n;
        values_[base + at] = (*angles)[static_cast<glm::length_t>(n)] * k;
      }
    }
    if (continuity_) continuity_->apply(std::span<double>(values_).subspan(1));
    values_.insert(values_.end(), extra.begin(), extra.end());
    sample_.layout = layout_;
    out.emit(sample_, values_);
  }

  const InterpOptions& o_;
  const Convention& conv_;
  const Convention& to_;  // of the output
  Times times_;
  std::vector<Keyframe> window_;  // at most four keyframes
  bool started_ = false;
  double first_t_ = 0;  // of the first keyframe, for messages
  const io::Layout* layout_ = nullptr;
  io::Record sample_;  // output records: the time and the rotation, no pass-through
  std::vector<double> values_;
  std::optional<Continuity> continuity_;  // --continuous
  std::vector<double> extra_;             // --lerp's fields of a sample
};

// A time option's value: a decimal or a fraction p/q, exactly.
Rational time_value(const std::string& flag, const std::string& text) {
  const std::optional<Rational> r = parse_rational(text);
  if (!r && io::parse_number(text)) {  // a number, but none exact arithmetic holds (1e-300)
    throw UsageError(flag + " " + text + ": times are exact: give a decimal of at most 18 digits without an exponent, or a fraction p/q");
  }
  if (!r) throw UsageError(flag + " " + text + ": give a decimal (0.04) or a fraction (1/25)");
  return *r;
}

Times sampling_times(const InterpOptions& o) {
  if (!o.at.empty()) {  // in the order given
    std::vector<double> at;
    std::string item;
    std::string list = o.at;
    for (char& c : list) {
      if (c == ' ' || c == '\t') c = ',';
    }
    for (std::size_t from = 0; from <= list.size();) {
      const std::size_t comma = std::min(list.find(',', from), list.size());
      item = list.substr(from, comma - from);
      from = comma + 1;
      if (item.empty()) continue;
      at.push_back(to_double(time_value("--at", item)));
      if (at.size() > 1 && at.back() < at[at.size() - 2]) {
        throw UsageError("--at times are sampled in the order given, which must not decrease: " + item +
                         " after " + num(at[at.size() - 2]));
      }
    }
    if (at.empty()) throw UsageError("--at: give one or more times");
    return Times(std::move(at));
  }
  if (o.steps > 0) return Times({});
  Rational dt;
  double rounding = 0;  // of a decimal --dt: half a unit of its last digit
  if (!o.fps.empty()) {
    const Rational fps = time_value("--fps", o.fps);
    if (fps.num <= 0) throw UsageError("--fps " + o.fps + ": must be positive");
    dt = Rational{fps.den, fps.num};
  } else {
    dt = time_value("--dt", o.dt);
    if (dt.num <= 0) throw UsageError("--dt " + o.dt + ": must be positive");
    const std::size_t point = o.dt.find('.');
    if (o.dt.find('/') == std::string::npos && point != std::string::npos &&
        o.dt.find_first_of("eE") == std::string::npos) {
      rounding = 0.5 * std::pow(10.0, -static_cast<double>(o.dt.size() - point - 1));
    }
  }
  std::optional<Rational> start, end;
  if (!o.start.empty()) start = time_value("--start", o.start);
  if (!o.end.empty()) end = time_value("--end", o.end);
  if (start && end && less(*end, *start)) throw UsageError("--end " + o.end + " is before --start " + o.start);
  return Times(dt, rounding, start, end);
}

int run_interp(const InterpOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  const int sampling = (o.at.empty() ? 0 : 1) + (o.dt.empty() ? 0 : 1) + (o.fps.empty() ? 0 : 1) +
                       (o.steps_given ? 1 : 0);
  if (sampling != 1) throw UsageError("give one of --at, --dt, --fps and --steps");
  if (o.steps_given && o.steps < 1) {
    throw UsageError("--steps " + std::to_string(o.steps) + ": give 1 or more steps per segment");
  }
  if ((!o.start.empty() || !o.end.empty()) && o.dt.empty() && o.fps.empty()) {
    throw UsageError("--start and --end set the grid of --dt or --fps");
  }
  Interpolator interp(o, conv, out_conv, sampling_times(o));

  Flow flow;
  const std::size_t n_extra = o.lerp.size();
  flow.accepts = [&](std::size_t n, bool command_line) {
    return command_line ? n % 2 == 0 && takes_count(o.from, n / 2, conv)
                        : n >= 1 + n_extra && takes_count(o.from, n - 1 - n_extra, conv);
  };
  flow.expects = "a time and " + describe_values(o.from, conv) +
                 " per keyframe (on the command line: two rotations)";
  auto decode_at = [&](std::span<const double> v, std::size_t offset, Notes& notes, Vec3& angles) {
    try {
      const Pose p = decode_pose(o.from, v, conv, notes);
      if (o.from == Rep::euler) {  // as given: in sequence order, however listed
        const std::size_t first = conv.pose ? 3 : 0;  // after tx ty tz
        for (std::size_t n = 0; n < 3; ++n) {
          const std::size_t from = conv.xyz_angles ? static_cast<std::size_t>(conv.order.axes[n]) : n;
          angles[static_cast<glm::length_t>(n)] = v[first + from];
        }
      }
      return p;
    } catch (const InvalidValue& e) {
      throw InvalidValue(e.what(), e.value_index() < 0 ? static_cast<int>(offset)
                                                       : static_cast<int>(offset) + e.value_index());
    }
  };
  // --time-column N: in positional records, the time is value N, the rotation the rest.
  std::size_t time_position = 0;
  std::optional<std::string> time_name;
  if (!o.time_column.empty()) {
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(o.time_column.data(), o.time_column.data() + o.time_column.size(), n);
    if (ec == std::errc() && end == o.time_column.data() + o.time_column.size()) {
      if (n == 0) throw UsageError("--time-column 0: positions count from 1");
      time_position = n;
    } else {
      time_name = o.time_column;
    }
  }
  // --columns listing the time first, by name: that name is the time's.
  if (!time_name && time_position == 0 && !o.common.columns.empty()) {
    const std::string& g = o.common.columns.front();
    const std::string first = g.substr(0, g.find(','));
    if (!first.empty() && first.find_first_not_of("0123456789-") != std::string::npos) time_name = first;
  }
  flow.record = [&](const io::Record& in, Sink& out, Notes& notes) {
    const std::span<const double> v = in.values;  // (the time first: the reader puts it there)
    Vec3 angles(0.0);
    const Vec3* given = o.from == Rep::euler ? &angles : nullptr;
    if (in.line == 0) {  // A B on the command line: keyframes at 0 and 1
      const std::size_t n = v.size() / 2;
      if (n_extra != 0) throw UsageError("--lerp takes keyframe records with named fields");
      const Pose a = decode_at(v.first(n), 0, notes, angles);
      interp.add(0, a, given, {}, in, out);
      const Pose b = decode_at(v.subspan(n), n, notes, angles);
      interp.add(1, b, given, {}, in, out);
      return;
    }
    const io::Layout* named = in.layout != nullptr ? in.layout : in.groups.empty() ? nullptr : in.groups.front().layout;
    if (n_extra != 0 && named == nullptr) {
      throw InvalidValue("--lerp names fields: give the keyframes a header or named members");
    }
    const Pose p = decode_at(v.subspan(1, v.size() - 1 - n_extra), 1, notes, angles);
    interp.add(v[0], p, given, v.last(n_extra), in, out);
  };
  flow.end = [&](Sink& out) { interp.finish(out); };
  flow.explain = [&](std::span<const double> v) {
    static const char* const kMethods[] = {"slerp", "nlerp", "euler", "squad", "step"};
    const std::string method = kMethods[static_cast<int>(o.method)];
    if (o.at.empty() || o.at.find_first_of(", ") != std::string::npos || o.method == Method::squad) {
      throw UsageError("explain interp shows one time between two rotations: give --at T (slerp, nlerp, euler, step)");
    }
    return explain_interp(o.from, o.to, {o.common, conv, out_conv}, v, to_double(time_value("--at", o.at)), method);
  };

  // Named records: a time field (t, time, timestamp, or --time-column's name or position),
  // kept by name, then the rotation's fields as convert reads them: flat names and their
  // families, or one member holding them ({"t": 0, "quat": [...]}, written back so).
  io::Family time{{{"t"}, {"time"}, {"timestamp"}, {"%time"}}, io::Family::Role::time, false};
  if (time_name) {
    refuse_rotation_field("--time-column", *time_name, o.from, conv);
    time = io::Family::named(*time_name, io::Family::Role::time);
  }
  time.position = time_position;
  const std::size_t out_count = output_count(o.to, out_conv);
  const std::vector<std::string> out_names = field_names(o.to, out_conv, out_count);
  for (std::size_t count : value_counts(o.from, conv)) {
    std::vector<io::Family> in = {time};
    for (io::Family& f : rotation_families(o.from, conv, count)) in.push_back(std::move(f));
    const int rotation = static_cast<int>(in.size()) - 1;
    std::vector<io::OutNames> outs = {io::OutNames{time.forms, 0}};
    for (io::OutNames& n : rotation_outs(o.to, out_conv, rotation - 1, rotation)) outs.push_back(std::move(n));
    if (!o.lerp.empty()) {  // records with the time and the rotation, but not --lerp's fields
      flow.hints.push_back({io::Layout::flat(in, {}), "--lerp " + join(o.lerp) + ": the records have no such field"});
    }
    for (const std::string& f : o.lerp) {  // --lerp's fields, by their names
      in.push_back(io::Family::named(f));
      outs.push_back(io::OutNames{in.back().forms, static_cast<int>(in.size()) - 1});
    }
    flow.layouts.push_back(io::Layout::flat(std::move(in), std::move(outs)));
  }
  for (io::Hint& h : rotation_hints(o.from, conv)) flow.hints.push_back(std::move(h));
  flow.lead = time_position;
  flow.lead_flag = "--time-column " + o.time_column;
  for (const std::vector<std::string>& names : time.forms) {
    if (time.position != 0) break;  // (a nested record names its time)
    std::vector<std::string> members = {names.front(), std::string(rep_name(o.from))};
    std::vector<std::string> out = {names.front()};
    out.insert(out.end(), out_names.begin(), out_names.end());
    members.insert(members.end(), o.lerp.begin(), o.lerp.end());
    out.insert(out.end(), o.lerp.begin(), o.lerp.end());
    flow.layouts.push_back(io::Layout::nested_member(std::move(members), std::move(out), std::string(rep_name(o.to)),
                                                     nested_rows(o.to, out_conv), 1, n_extra));
  }
  // The time (exact), the rotation (or pose), then --lerp's fields (each at its own size).
  flow.scales = {Scale{}};
  for (Scale s : value_scales(o.to, out_conv)) {
    s.half_open = false;  // (Euler keyframes are written as given, in no range)
    flow.scales.push_back(s);
  }
  flow.scales.insert(flow.scales.end(), n_extra, Scale{Scale::Kind::own, 0.0});
  // --columns with --time-column: the time first, then the rotation's fields, then
  // --lerp's (added when the group does not list them).
  CommonOptions common = o.common;
  if (!common.columns.empty()) {
    std::string& g = common.columns.front();
    const std::string first = g.substr(0, g.find(','));
    if (!o.time_column.empty() && first != o.time_column) g.insert(0, o.time_column + ",");
    for (const std::string& f : o.lerp) {
      if (("," + g + ",").find("," + f + ",") == std::string::npos) g.append(",").append(f);
    }
  }
  return run_flow(common, args, flow);
}

}  // namespace

void setup_interp(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<InterpOptions>();
  CLI::App* cmd = app.add_subcommand(
      "interp", "Interpolate keyframes: slerp, nlerp, the lecture's Euler method, squad");
  cmd->allow_extras();
  add_rep_option(*cmd, "--from", opts->from, "Representation of the keyframes (default quat)");
  CLI::Option* to =
      add_rep_option(*cmd, "--to", opts->to, "Representation written, or all (default: the --from)", true);
  const std::string sampling = "Sampling (give one)";
  cmd->add_option("--at", opts->at,
                  "Sample at these times, in this order (T,T,...; decimals or fractions; between A "
                  "and B: 0 to 1)")
      ->type_name("T,...")
      ->group(sampling);
  cmd->add_option("--dt", opts->dt,
                  "Sample every DT (a decimal or a fraction p/q), from the first keyframe to the last")
      ->type_name("DT")
      ->group(sampling);
  cmd->add_option("--fps", opts->fps, "Sample N times a second: --dt 1/N (N may be 30000/1001)")
      ->type_name("N")
      ->group(sampling);
  cmd->add_option("--start", opts->start, "The grid of --dt or --fps starts here (default: the first keyframe)")
      ->type_name("T")
      ->group(sampling);
  cmd->add_option("--end", opts->end, "... and ends here (default: the last keyframe)")
      ->type_name("T")
      ->group(sampling);
  CLI::Option* steps = cmd->add_option("--steps", opts->steps,
                  "N equal steps per segment: (K-1)N+1 samples, each keyframe once")
      ->type_name("N")
      ->group(sampling);
  const std::map<std::string, Method> methods = {{"slerp", Method::slerp},
                                                 {"nlerp", Method::nlerp},
                                                 {"euler", Method::euler},
                                                 {"squad", Method::squad},
                                                 {"step", Method::step}};
  cmd->add_option("--method", opts->method,
                  "slerp (default: constant angular velocity, shorter arc), nlerp, euler (each "
                  "angle linearly, in --order), squad (a spline, smooth in time), step (each keyframe held "
                  "until the next: glTF STEP)")
      ->type_name("METHOD")
      ->transform(CLI::Validator(
          [methods](std::string& v) -> std::string {
            const auto m = methods.find(v);
            if (m != methods.end()) {
              v = std::to_string(static_cast<int>(m->second));
              return {};
            }
            std::vector<std::string> names;
            for (const auto& [name, method] : methods) names.push_back(name);
            return "unknown method '" + v + "'; one of slerp, nlerp, euler, squad, step" + did_you_mean(v, names);
          },
          "", ""));
  cmd->add_option("--lerp", opts->lerp,
                  "Other fields interpolated with the rotation (a position, a field of view): "
                  "linearly, or on squad's C1 cubic; others are not written into samples")
      ->delimiter(',')
      ->type_name("NAME,...");
  cmd->add_option("--time-column", opts->time_column,
                  "The time's field: a name, or a 1-based position (default: t, time or timestamp; "
                  "the first value)")
      ->type_name("NAME|N");
  cmd->add_flag("--extrapolate", opts->extrapolate,
                "Allow times outside the keyframes: the first or last segment's curve continues");
  add_options(*cmd, opts->common, kRotationStream | kTime);
  cmd->footer(
      "Values: two rotations A and B on the command line, or, on standard input, one\n"
      "keyframe per record: a time, then a rotation (named fields: t or time, then the\n"
      "rotation's names). Times must strictly increase. Output: the time, then the rotation.\n\n"
      "Example (the lecture's keyframes (0,0,0) and (90,90,0), halfway by slerp):\n"
      "  $ orient interp --from euler --to quat 0 0 0  90 90 0 --at 0.5\n"
      "  0.5 0.8660254037844387 0.28867513459481287 0.28867513459481287 "
      "-0.28867513459481287\n");
  cmd->callback([cmd, opts, to, steps, &ctx] {
    if (to->count() == 0) opts->to = opts->from;
    opts->steps_given = steps->count() != 0;
    opts->common.explain = ctx.explain;
    ctx.status = run_interp(*opts, command_values(*cmd));
  });
}

}  // namespace orient::cli
