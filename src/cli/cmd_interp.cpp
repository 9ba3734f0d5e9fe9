// interp: keyframe interpolation and resampling. `orient interp A B --at T,...` between
// two rotations, or a stream of keyframes (a time, then a rotation) resampled --at given
// times, every --dt, or in --steps per segment, by slerp, nlerp, the lecture's Euler
// method, or a squad spline. Holds a window of four keyframes, never the stream.
#include <algorithm>
#include <charconv>
#include <cstdio>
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
#include "core/times.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::cli {

namespace {

using Method = InterpMethod;

struct InterpOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  Rep to = Rep::quat;  // default: the --from
  std::string at;
  std::string dt, fps;        // --dt, --fps: decimals or fractions p/q
  std::string to_fps;         // --to-fps: with --time-unit frames, the rate sampled at
  std::string start, end;     // --start, --end: the grid's (default: the keyframes')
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

// The times to sample, exactly, in the time field's units: the --at list in its order
// (never decreasing), or a grid: sample k at start + k dt, from --start (default the first
// keyframe) to --end (default the last keyframe). A decimal dt that rounds a simple
// fraction (0.0333333, 1/30) writes the last keyframe in place of the grid's nearest
// sample when the keyframe lies on the fraction's grid.
class Times {
 public:
  explicit Times(std::vector<Rational> at) : at_(std::move(at)) {}
  Times(Rational dt, std::optional<Rational> start, std::optional<Rational> end, std::optional<Rational> fraction)
      : grid_(true), dt_(dt), start_(start), end_(end), fraction_(fraction) {}

  bool grid() const { return grid_; }
  bool bounded() const { return end_.has_value(); }  // a grid with --end
  /// The first keyframe's time: the grid's start unless --start gave one.
  void first_keyframe(const Rational& t0) {
    if (grid_ && !start_) start_ = t0;
    next_ = 0;
    cache();
  }
  bool empty() const { return grid_ ? (end_ && compare(*end_, now_) < 0) : next_ >= at_.size(); }
  const Rational& peek() const { return grid_ ? now_ : at_[next_]; }
  void pop() {
    ++next_;
    if (grid_) cache();
  }
  std::size_t index() const { return next_; }
  /// With a dt that rounds a fraction: the index of the grid sample that is `last` on the
  /// fraction's grid from the start, when `last` lies on it; nullopt otherwise.
  std::optional<std::size_t> fraction_index(const Rational& last) const {
    if (!grid_ || !fraction_ || !start_) return std::nullopt;
    const std::optional<Rational> span = difference(last, *start_);
    const std::optional<Rational> n = span ? quotient(*span, *fraction_) : std::nullopt;
    if (!n || n->den != 1 || n->num < 0) return std::nullopt;
    return static_cast<std::size_t>(n->num);
  }
  const std::optional<Rational>& fraction() const { return fraction_; }

 private:
  void cache() {
    if (!grid_ || !start_) return;
    const std::optional<Rational> t = add_multiple(*start_, static_cast<long long>(next_), dt_);
    if (!t) throw InvalidValue("the sampling grid runs past exact arithmetic at sample " + std::to_string(next_));
    now_ = *t;
  }

  std::vector<Rational> at_;
  bool grid_ = false;
  Rational dt_;
  std::optional<Rational> start_, end_, fraction_;
  Rational now_;
  std::size_t next_ = 0;
};

class Interpolator {
 public:
  Interpolator(const InterpOptions& o, const Convention& conv, const Convention& to, Times times, std::string dt_text)
      : o_(o), conv_(conv), to_(to), times_(std::move(times)), dt_text_(std::move(dt_text)) {
    if (o.common.continuous) continuity_.emplace(o.to, to);
  }

  /// A keyframe at exact time `t`, written as `text`.
  void add(const Rational& t, const std::string& text, const Pose& p, const Vec3* given_angles,
           std::span<const double> extra, const io::Record& shape, Sink& out) {
    const UnitQuat& q = p.q;
    if (!times_exact_.empty() && compare(t, times_exact_.back()) <= 0) {
      throw InvalidValue("times must strictly increase: " + text + " after " + texts_.back(), 0);
    }
    if (window_.empty()) {
      times_.first_keyframe(t);
      origin_ = t;
      first_text_ = text;
    }
    const std::optional<Rational> rel = difference(t, origin_);
    if (!rel) throw InvalidValue("the time " + text + " is beyond exact arithmetic from the first, " + first_text_, 0);
    Keyframe k{to_double(*rel), q, q,
               given_angles != nullptr ? *given_angles
                                       : in_unit(quat_to_euler(conv_.order, conv_.frame ? from_reference(*conv_.frame, q) : q).angles), p.t,
               std::vector<double>(extra.begin(), extra.end())};
    if (!window_.empty() && glm::dot(window_.back().aligned.quat(), q.quat()) < 0) k.aligned = -q;
    // (A --columns group names its fields in its own layout.)
    set_layout(shape.layout != nullptr ? shape.layout : shape.groups.empty() ? nullptr : shape.groups.front().layout);
    window_.push_back(k);
    times_exact_.push_back(t);
    texts_.push_back(text);
    const std::size_t n = window_.size();
    if (n >= 3) segment(n - 3, /*last=*/false, out);  // its far tangent needs the next key
    if (n == 4) {
      window_.erase(window_.begin());
      times_exact_.erase(times_exact_.begin());
      texts_.erase(texts_.begin());
    }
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
    const Segment seg(window_, i, o_.method, conv_.order, conv_.unit, conv_.frame ? &*conv_.frame : nullptr);
    const Keyframe& a = seg.a();
    const Keyframe& b = seg.b();
    const Rational &ta = times_exact_[i], &tb = times_exact_[i + 1];
    const bool first = !started_;
    started_ = true;
    const std::optional<Rational> span = difference(tb, ta);
    const double h = span ? to_double(*span) : b.t - a.t;
    // u from exact differences: (t - a) / (b - a), each exact, rounded once.
    auto fraction_of = [&](const Rational& t) {
      const std::optional<Rational> d = difference(t, ta);
      const std::optional<Rational> u = d && span ? quotient(*d, *span) : std::nullopt;
      return u ? to_double(*u) : (to_double(t) - to_double(ta)) / h;
    };
    auto sample = [&](const Rational& t, double u) {
      seg.extras(u, extra_);
      write(t, nullptr, seg.rotation(u), seg.position(u), extra_, out, lerped(seg, u));
    };
    if (o_.steps > 0) {
      for (int m = 0; m < o_.steps; ++m) {
        if (m == 0) {
          write(ta, &texts_[i], a.given, a.pos, a.extra, out, given(a));
        } else {  // a + (b - a) m / steps, exactly
          const std::optional<Rational> step = span ? product(*span, Rational{m, o_.steps}) : std::nullopt;
          const std::optional<Rational> t = step ? add_multiple(ta, 1, *step) : std::nullopt;
          if (!t) throw InvalidValue("--steps: the times are beyond exact arithmetic");
          sample(*t, static_cast<double>(m) / o_.steps);
        }
      }
      if (last) write(tb, &texts_[i + 1], b.given, b.pos, b.extra, out, given(b));
      return;
    }
    const std::optional<std::size_t> keyframe_at = last ? times_.fraction_index(tb) : std::nullopt;
    while (!times_.empty()) {
      Rational t = times_.peek();
      if (keyframe_at && times_.index() == *keyframe_at && compare(t, tb) != 0) {
        note_fraction(t, tb);  // the grid's nearest sample of a rounded fraction: the keyframe
        t = tb;
      }
      if (compare(t, ta) < 0 && !(first && o_.extrapolate)) outside(t);
      if (!last && compare(t, tb) >= 0) return;
      if (last && compare(t, tb) > 0) {
        if (times_.grid() && !times_.bounded()) return;  // the frame times end with the keyframes
        if (!o_.extrapolate) outside(t);
      }
      times_.pop();
      if (compare(t, ta) == 0) {
        write(t, &texts_[i], a.given, a.pos, a.extra, out, given(a));
      } else if (compare(t, tb) == 0) {
        write(t, &texts_[i + 1], b.given, b.pos, b.extra, out, given(b));
        if (keyframe_at && !times_.bounded()) return;
      } else {
        sample(t, fraction_of(t));
      }
    }
  }

  void note_fraction(const Rational& sample, const Rational& key) {
    const Rational& f = *times_.fraction();
    std::fprintf(stderr,
                 "orient: note: --dt %s is 1/%s rounded: the last keyframe, %s, is written in place of the "
                 "grid's sample %s; --fps %s says 1/%s exactly\n",
                 dt_text_.c_str(), time_text(Rational{f.den, f.num}).c_str(), texts_.back().c_str(),
                 time_text(sample).c_str(), time_text(Rational{f.den, f.num}).c_str(),
                 time_text(Rational{f.den, f.num}).c_str());
    (void)key;
  }

  // Euler keyframes written as Euler angles are written as given (190 stays 190), and
  // --method euler's and step's samples as Segment::angles says: never their round trip
  // through a rotation, which would wrap them.
  std::optional<Vec3> lerped(const Segment& seg, double u) const {
    if (o_.to != Rep::euler || (o_.method == Method::step && o_.from != Rep::euler)) return std::nullopt;
    return seg.angles(u);
  }
  // A keyframe's angles as given, when that is the branch its samples are on: --method
  // euler and step write the input's angles (190 to 350 passes 270); the others write the
  // rotation's, in the written ranges, so a keyframe of 200 between samples of -164 and
  // -154 is written -160 (and one already in range as given, byte for byte).
  std::optional<Vec3> given(const Keyframe& k) const {
    if (o_.from != Rep::euler || o_.to != Rep::euler) return std::nullopt;
    if (o_.method == Method::euler || o_.method == Method::step) return k.angles;
    const Vec3 own = in_unit(quat_to_euler(conv_.order, conv_.frame ? from_reference(*conv_.frame, k.given) : k.given).angles);
    const double degrees = conv_.unit == AngleUnit::degrees ? 1 : 180 / kPi;
    for (glm::length_t n = 0; n < 3; ++n) {
      if (std::abs(own[n] - k.angles[n]) * degrees > kSameReadingDegrees) return std::nullopt;
    }
    return k.angles;
  }
  Vec3 in_unit(const Vec3& radians) const {
    return conv_.unit == AngleUnit::degrees ? radians * (180 / kPi) : radians;
  }

  // One keyframe only: every sample is that rotation, at its time or extrapolated.
  void single(Sink& out) {
    const Keyframe& k = window_.front();
    if (o_.steps > 0) {
      write(times_exact_.front(), &texts_.front(), k.given, k.pos, k.extra, out, given(k));
      return;
    }
    while (!times_.empty()) {
      const Rational t = times_.peek();
      const bool at_key = compare(t, times_exact_.front()) == 0;
      if (!at_key && !o_.extrapolate) outside(t);
      times_.pop();
      write(t, at_key ? &texts_.front() : nullptr, k.given, k.pos, k.extra, out, given(k));
      if (times_.grid() && !times_.bounded()) return;
    }
  }

  [[noreturn]] void outside(const Rational& t) const {
    throw InvalidValue("time " + time_text(t) + " is outside the keyframes, " + first_text_ + " to " + texts_.back() +
                       " (--extrapolate continues the curve)");
  }

  // The layout samples are written under: the record's, less its time, which each sample
  // writes as a field of its own (its text exact: 1403636579758555392 is no double).
  void set_layout(const io::Layout* l) {
    if (l == record_layout_ && sample_.passthrough.size() == 1) return;
    record_layout_ = l;
    sample_.passthrough.assign(1, io::Field{"", "", io::Field::Kind::text});
    sample_.values_at = 1;
    sample_.layout = nullptr;
    if (l == nullptr) return;
    sample_layout_ = l->time_apart();
    sample_.passthrough.front().name = l->out.empty() ? "t" : l->out.front();
    sample_.layout = &sample_layout_;
  }

  void write(const Rational& t, const std::string* text, const UnitQuat& q, const Vec3& pos,
             const std::vector<double>& extra, Sink& out, std::optional<Vec3> angles = std::nullopt) {
    values_.clear();
    Notes notes;
    encode_pose(o_.to, Pose{q, pos}, to_, values_, notes);
    // The angles themselves (input unit), last, when the output's are the input's kind:
    // the same sequence about the same axes.
    const bool same_frame = (to_.frame ? to_.frame->code : "") == (conv_.frame ? conv_.frame->code : "");
    if (angles && to_.order == conv_.order && same_frame && to_.negated_axes == conv_.negated_axes) {
      const double k = to_.unit == conv_.unit ? 1 : to_.unit == AngleUnit::degrees ? 180 / kPi : kPi / 180;
      const std::size_t base = values_.size() - 3;
      for (std::size_t n = 0; n < 3; ++n) {
        const EulerSlot s = euler_slot(to_, n);
        values_[base + s.at] = s.sign * (*angles)[static_cast<glm::length_t>(n)] * k;
      }
    }
    if (continuity_) continuity_->apply(values_);
    values_.insert(values_.end(), extra.begin(), extra.end());
    if (sample_.passthrough.empty()) set_layout(nullptr);
    std::string& written = sample_.passthrough.front().text;
    if (o_.common.precision >= 0) {  // --precision: every time to its digits, as every number
      written.clear();
      io::append_number(written, to_double(t), o_.common.precision);
    } else {
      written = text != nullptr ? *text : time_text(t);  // a keyframe's as it was written
    }
    out.emit(sample_, values_);
  }

  const InterpOptions& o_;
  const Convention& conv_;
  const Convention& to_;  // of the output
  Times times_;
  std::string dt_text_;           // --dt as given, for the note on a rounded fraction
  std::vector<Keyframe> window_;  // at most four keyframes...
  std::vector<Rational> times_exact_;  // ... their times, exactly ...
  std::vector<std::string> texts_;     // ... and as written
  Rational origin_;                    // the first keyframe's time: window_'s t are from it
  std::string first_text_;
  bool started_ = false;
  const io::Layout* record_layout_ = nullptr;
  io::Layout sample_layout_;
  io::Record sample_;  // output records: the time (a field), the rotation
  std::vector<double> values_;
  std::optional<Continuity> continuity_;  // --continuous
  std::vector<double> extra_;             // --lerp's fields of a sample
};

// The units of the time field, and what a second is in them.
struct TimeUnits {
  TimeUnit unit = TimeUnit::s;
  Rational fps{0, 1};           // frames: their rate (--fps)
  Rational per_second{1, 1};    // time units a second
};

// A time option's value in the time field's units: a decimal or a fraction, in seconds
// unless it carries a unit (10ms), the field counts frames (then frames), or it is a
// point of the field's own clock (`in_field`: --start, --end, --at, copied from the file).
Rational time_value(const std::string& flag, const std::string& text, const TimeUnits& u, int* decimals = nullptr,
                    bool in_field = false) {
  const std::optional<Quantity> q = parse_quantity(text);
  if (!q && io::parse_number(text)) {  // a number, but none exact arithmetic holds (1e-300)
    throw UsageError(flag + " " + text + ": times are exact: give a decimal of at most 18 digits without an exponent, or a fraction p/q");
  }
  if (!q) throw UsageError(flag + " " + text + ": give a decimal (0.04) or a fraction (1/25), in seconds or with a unit (10ms, 1000000ns)");
  if (decimals != nullptr) *decimals = q->unit ? -1 : q->decimals;
  std::optional<Rational> v;
  if (q->unit && u.unit == TimeUnit::frames && u.fps.num == 0) {
    throw UsageError(flag + " " + text + ": the time field counts frames: give their rate with --fps to read a time in seconds");
  }
  if (q->unit) {  // (of the unit written) -> seconds -> the field's units
    const std::optional<Rational> seconds = quotient(q->value, per_second(*q->unit, {}));
    v = seconds ? product(*seconds, u.per_second) : std::nullopt;
  } else {
    v = u.unit == TimeUnit::frames || in_field ? std::optional<Rational>(q->value) : product(q->value, u.per_second);
  }
  if (!v) throw UsageError(flag + " " + text + ": beyond exact arithmetic in " + std::string(time_unit_name(u.unit)));
  return *v;
}

Times sampling_times(const InterpOptions& o, const TimeUnits& u) {
  if (!o.at.empty()) {  // in the order given
    std::vector<Rational> at;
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
      at.push_back(time_value("--at", item, u, nullptr, true));
      if (at.size() > 1 && compare(at.back(), at[at.size() - 2]) < 0) {
        throw UsageError("--at times are sampled in the order given, which must not decrease: " + item +
                         " after " + time_text(at[at.size() - 2]));
      }
    }
    if (at.empty()) throw UsageError("--at: give one or more times");
    return Times(std::move(at));
  }
  if (o.steps > 0) return Times(std::vector<Rational>{});
  Rational dt;
  std::optional<Rational> fraction;  // a decimal --dt's fraction, when it rounds one
  const bool frames = u.unit == TimeUnit::frames;
  if (frames && !o.to_fps.empty()) {  // frames at --fps, sampled at --to-fps: fps / to_fps frames
    const std::optional<Quantity> r = parse_quantity(o.to_fps);
    if (!r || r->unit || r->value.num <= 0) throw UsageError("--to-fps " + o.to_fps + ": give a positive rate (12, 30000/1001)");
    dt = *quotient(u.fps, r->value);
  } else if (!frames && !o.fps.empty()) {
    const std::optional<Quantity> r = parse_quantity(o.fps);
    if (!r || r->unit || r->value.num <= 0) throw UsageError("--fps " + o.fps + ": give a positive rate (30, 30000/1001)");
    const std::optional<Rational> step = quotient(u.per_second, r->value);
    if (!step) throw UsageError("--fps " + o.fps + ": beyond exact arithmetic");
    dt = *step;
  } else if (!o.dt.empty()) {
    int decimals = -1;
    dt = time_value("--dt", o.dt, u, &decimals);
    if (dt.num <= 0) throw UsageError("--dt " + o.dt + ": must be positive");
    const std::optional<Quantity> q = parse_quantity(o.dt);
    if (const std::optional<Rational> f = rounded_fraction(q->value, decimals)) {
      fraction = frames ? *f : product(*f, u.per_second);
    }
  } else {
    dt = Rational{1, 1};  // frames at --fps: every frame
  }
  std::optional<Rational> start, end;
  if (!o.start.empty()) start = time_value("--start", o.start, u, nullptr, true);
  if (!o.end.empty()) end = time_value("--end", o.end, u, nullptr, true);
  if (start && end && compare(*end, *start) < 0) throw UsageError("--end " + o.end + " is before --start " + o.start);
  return Times(dt, start, end, fraction);
}

// What the time field counts (seconds, ms, us, ns, or frames at --fps), and the one
// sampling given: --at, --dt, --fps (for frames, --to-fps; every frame when none), --steps.
// `written`: the unit the time field's name says (io::Layout::time_unit), for time_unit_of.
TimeUnits time_units(const InterpOptions& o, const std::string& written, std::string_view time = {},
                     bool* inferred = nullptr) {
  // What the time field counts: seconds, ms, us, ns, or frames at --fps.
  TimeUnits units;
  units.unit = time_unit_of(o.common, written, time, inferred);
  const bool frames = units.unit == TimeUnit::frames;
  if (frames) {  // the rate, where a time in seconds or --to-fps needs it
    const std::optional<Quantity> fps = parse_quantity(o.fps);
    const std::string counted = o.common.time_unit.empty() ? "the time field counts frames" : "--time-unit frames";
    if (!o.fps.empty() && (!fps || fps->unit || fps->value.num <= 0)) {
      throw UsageError("--fps " + o.fps + ": give the frames' rate (24, 30000/1001)");
    }
    if (o.fps.empty() && !o.to_fps.empty()) throw UsageError(counted + ": give the frames' rate with --fps (24, 30000/1001)");
    if (fps) units.fps = fps->value;
  } else if (!o.to_fps.empty()) {
    throw UsageError("--to-fps " + o.to_fps + " resamples frame numbers: give --time-unit frames and their --fps");
  }
  units.per_second = per_second(units.unit, units.fps);
  const int sampling = (o.at.empty() ? 0 : 1) + (o.dt.empty() ? 0 : 1) + (o.steps_given ? 1 : 0) +
                       (frames ? (o.to_fps.empty() ? 0 : 1) : (o.fps.empty() ? 0 : 1));
  if (sampling > 1 || (sampling == 0 && !frames)) {
    throw UsageError(frames ? "give one of --at, --dt, --to-fps and --steps (or none: every frame)"
                            : "give one of --at, --dt, --fps and --steps");
  }
  if (o.steps_given && o.steps < 1) {
    throw UsageError("--steps " + std::to_string(o.steps) + ": give 1 or more steps per segment");
  }
  if ((!o.start.empty() || !o.end.empty()) && (!o.at.empty() || o.steps_given)) {
    throw UsageError("--start and --end set the grid of --dt or --fps");
  }
  return units;
}

// The layouts of named records: a time field (t, time, timestamp, or --time-column's name
// or position), kept by name, then the rotation's fields as convert reads them: flat names
// and their families, or one member holding them ({"t": 0, "quat": [...]}, written back so).
void add_layouts(Flow& flow, const InterpOptions& o, const Convention& conv, const Convention& out_conv,
                 const std::optional<std::string>& time_name, std::size_t time_position) {
  const std::size_t n_extra = o.lerp.size();
  io::Family time{{{"t"}, {"time"}, {"timestamp"}, {"%time"}, {"frame"}}, io::Family::Role::time, false};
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
  flow.lead_flag = "--time-column " + o.common.time_column;
  flow.keep_time = true;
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
}

int run_interp(const InterpOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  // The time field's unit is --time-unit's, or its name's (known with the first keyframe):
  // the options are checked now when it cannot change, and the sampling made with it.
  if (!o.common.time_unit.empty()) sampling_times(o, time_units(o, ""));
  std::optional<TimeUnits> units;
  std::optional<Interpolator> interp;
  std::string written_unit;  // the first keyframe's, which every later one must share
  auto start = [&](const std::string& written, std::string_view time = {}, Notes* notes = nullptr) {
    bool inferred = false;
    written_unit = written;
    units = time_units(o, written, time, &inferred);
    if (inferred && notes != nullptr) notes->caveat = kNanosecondsInferred;
    interp.emplace(o, conv, out_conv, sampling_times(o, *units), o.dt);
  };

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
          const EulerSlot s = euler_slot(conv, n);
          angles[static_cast<glm::length_t>(n)] = s.sign * v[first + s.at];
        }
      }
      return p;
    } catch (const InvalidValue& e) {
      rethrow_at(e, static_cast<int>(offset));
    }
  };
  // --time-column N: in positional records, the time is value N, the rotation the rest.
  std::size_t time_position = 0;
  std::optional<std::string> time_name;
  if (!o.common.time_column.empty()) {
    time_position = time_column_of(o.common.time_column).value_or(0);  // (checked when parsed)
    if (time_position == 0) time_name = o.common.time_column;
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
      if (!interp) start("");
      const Pose a = decode_at(v.first(n), 0, notes, angles);
      interp->add(Rational{0, 1}, "0", a, given, {}, in, out);
      const Pose b = decode_at(v.subspan(n), n, notes, angles);
      interp->add(Rational{1, 1}, "1", b, given, {}, in, out);
      return;
    }
    const io::Layout* named = in.layout != nullptr ? in.layout : in.groups.empty() ? nullptr : in.groups.front().layout;
    if (n_extra != 0 && named == nullptr) {
      throw InvalidValue("--lerp names fields: give the keyframes a header or named members");
    }
    // The time exactly as written (the reader keeps its text: a double would round
    // 1403636579758555392 and 1700000000.123456789).
    const std::string& written = named != nullptr ? named->time_unit : std::string();
    if (!interp) {
      start(written, in.time, &notes);
    } else if (written != written_unit && o.common.time_unit.empty()) {
      throw InvalidValue("the time field's name says " + (written.empty() ? std::string("no unit") : written) +
                         ", where the first keyframe's said " + (written_unit.empty() ? std::string("none") : written_unit));
    }
    const std::optional<Rational> t = parse_time(in.time);
    if (!t) throw InvalidValue("not a time: " + io::shown(in.time) + " (a decimal or an integer)", 0);
    const Pose p = decode_at(v.subspan(1, v.size() - 1 - n_extra), 1, notes, angles);
    interp->add(*t, in.time, p, given, v.last(n_extra), in, out);
  };
  flow.end = [&](Sink& out) {
    if (!interp) start("");
    interp->finish(out);
  };
  flow.explain = [&](std::span<const double> v) {
    const std::string method(method_names()[static_cast<std::size_t>(o.method)]);
    if (o.at.empty() || o.at.find_first_of(", ") != std::string::npos || o.method == Method::squad) {
      throw UsageError("explain interp shows one time between two rotations: give --at T (slerp, nlerp, euler, step)");
    }
    return explain_interp(o.from, o.to, {o.common, conv, out_conv}, v, to_double(time_value("--at", o.at, time_units(o, ""))), method);
  };

  add_layouts(flow, o, conv, out_conv, time_name, time_position);
  // The time (exact), the rotation (or pose), then --lerp's fields (each at its own size).
  flow.scales.clear();  // (the time is written as a field, as exact as it was read)
  for (Scale s : value_scales(o.to, out_conv)) {
    s.half_open = false;  // (Euler keyframes are written as given, in no range)
    flow.scales.push_back(s);
  }
  flow.scales.insert(flow.scales.end(), n_extra, Scale{Scale::Kind::own, 0.0});
  // --columns with --time-column: the time first, then the rotation's fields, then
  // --lerp's (added when the group does not list them).
  CommonOptions common = time_first_in_columns(o.common);
  if (!common.columns.empty()) {
    std::string& g = common.columns.front();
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
      add_rep_option(*cmd, "--to", opts->to, "Representation written (default: the --from)", true);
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
  cmd->add_option("--fps", opts->fps,
                  "Sample N times a second: --dt 1/N (N may be 30000/1001); with --time-unit frames, the "
                  "frames' rate")
      ->type_name("N")
      ->group(sampling);
  cmd->add_option("--to-fps", opts->to_fps,
                  "With --time-unit frames: sample at this rate, the times still the frames' numbers "
                  "(--fps 24 --to-fps 12: frames 1, 3, 5, ...)")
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
  std::vector<std::string> names;
  for (std::string_view m : method_names()) names.emplace_back(m);
  cmd->add_option("--method", opts->method,
                  "slerp (default: constant angular velocity, shorter arc), nlerp, euler (each "
                  "angle linearly, in --order), squad (a spline, smooth in time), step (each keyframe held "
                  "until the next: glTF STEP)")
      ->type_name("METHOD")
      ->transform(CLI::Validator(
          [names](std::string& v) -> std::string {
            if (const std::optional<Method> m = parse_method(v)) {
              v = std::to_string(static_cast<int>(*m));
              return {};
            }
            std::string list;
            for (const std::string& n : names) list.append(list.empty() ? "" : ", ").append(n);
            return "unknown method '" + v + "'; one of " + list + did_you_mean(v, names);
          },
          "", ""));
  cmd->add_option("--lerp", opts->lerp,
                  "Other fields interpolated with the rotation (a position, a field of view): "
                  "linearly, or on squad's C1 cubic; others are not written into samples")
      ->delimiter(',')
      ->type_name("NAME,...");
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
