// A fuzz target over the whole record path: arbitrary bytes through format detection (or
// the format ORIENT_FUZZ_FORMAT names), the reader, decode and encode of every
// representation, and the writer of every format. It asserts what orient promises of
// any input (SPEC.md, "Bad input"): no crash, every output number finite, every output
// well formed (JSON parses, CSV rows have the first row's field count, text is numbers),
// a rejected record leaves nothing behind, and the bytes arriving one at a time give the
// same output and errors as arriving whole.
//
// Built with libFuzzer by tests/fuzz/run.sh (clang), and with replay.cpp as a plain
// program that CTest runs over the seed corpus and every crash ever found.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/quaternion.hpp"
#include "core/representation.hpp"
#include "io/blocks.hpp"
#include "io/format.hpp"
#include "io/number.hpp"
#include "support/chunk_source.hpp"

#ifndef ORIENT_FUZZ_FORMAT
#error "define ORIENT_FUZZ_FORMAT: csv, jsonl, json, text or detect"
#endif

namespace {

using namespace orient;

[[noreturn]] void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz: %s\n%s\n", what, detail.substr(0, 2000).c_str());
  std::abort();
}

// The layouts of a command that reads and writes one rotation of the same kind.
io::InputSpec make_spec(std::vector<Rep>& rep_of_layout) {
  io::InputSpec spec;
  const Convention conv;
  // Every representation read, in all's order (a quaternion's layout before Euler angles,
  // whose x y z family a position's names also fit: the reader takes the first layout that
  // matches).
  static_assert(std::size(kAllParts) + 1 == static_cast<std::size_t>(Rep::all) + 1, "all writes every representation");
  for (const Rep rep : kAllParts) {
    const std::vector<std::string> names = field_names(rep, conv, value_counts(rep)[0]);
    std::vector<std::vector<std::string>> forms = {names};
    for (std::vector<std::string>& f : field_families(rep, conv)) forms.push_back(std::move(f));
    spec.layouts.push_back(io::Layout::flat({io::Family{forms}}, {io::OutNames{forms, 0}}));
    rep_of_layout.push_back(rep);
    spec.layouts.push_back(io::Layout::nested_member({std::string(rep_name(rep))}, names, std::string(rep_name(rep)),
                                                     rep == Rep::mat ? 3U : 0U));
    rep_of_layout.push_back(rep);
  }
  // A pose by name (a position's family and a quaternion's, each with its own prefix,
  // written back in their places: JSON objects with holes in two members).
  const std::vector<std::vector<std::string>> position = position_families(), quat = {
      field_names(Rep::quat, conv, 4), field_families(Rep::quat, conv).front()};
  spec.layouts.push_back(io::Layout::flat({io::Family{position, io::Family::Role::position}, io::Family{quat}},
                                          {io::OutNames{position, 0}, io::OutNames{quat, 1}}));
  rep_of_layout.push_back(Rep::quat);
  return spec;
}

Rep positional_rep(std::size_t count) {
  return count == 3 ? Rep::euler : count == 4 ? Rep::quat : Rep::mat;
}

struct Run {
  std::string out[4];  // csv, jsonl, json, text
  std::string errors;
};

// The writers of every format: of a run, or of one block of it (--threads).
struct Lane {
  io::Output outputs[4] = {{io::Output::kMemory, false}, {io::Output::kMemory, false},
                           {io::Output::kMemory, false}, {io::Output::kMemory, false}};
  std::unique_ptr<io::Writer> writers[4];
  std::size_t written[4] = {};
};

enum class Stop { end, names, enough };

// Reads `reader`'s records through every conversion into `lane`: to the end, to a clash of
// output names (which ends a run), or until `enough` (asked before each record).
template <class Enough>
Stop pump(io::Reader& reader, Lane& lane, std::string& errors, const io::InputSpec& spec,
          const std::vector<Rep>& rep_of_layout, std::string_view data, Enough enough) {
  const Convention conv;
  io::Record rec;
  std::vector<double> values, other;  // (values: every group's output, in order)
  for (std::size_t guard = 0;; ++guard) {
    if (guard > data.size() + 8) broken("the reader does not advance", std::string(data));
    if (guard > 0 && enough()) return Stop::enough;
    try {
      if (!reader.next(rec)) return Stop::end;
    } catch (const io::InputError& e) {
      errors += e.where().text() + ": " + e.what() + "\n";
      continue;
    } catch (const io::NameError& e) {  // output names that clash: a usage error, the run ends
      errors += std::string(e.what()) + "\n";
      return Stop::names;
    }
    const bool layout_of_spec =
        rec.layout >= spec.layouts.data() && rec.layout < spec.layouts.data() + spec.layouts.size();
    // Each group (or the whole record) is one rotation, as the driver maps it; records
    // whose groups are of different kinds are skipped (the driver refuses them too).
    std::vector<std::pair<std::size_t, std::size_t>> parts;
    if (rec.groups.empty()) parts.push_back({0, rec.values.size()});
    for (const io::Group& g : rec.groups) parts.push_back({g.first, g.count});
    values.clear();
    bool ok = true;
    for (const auto& [first, count] : parts) {
      if (!ok || (count != parts.front().second)) {
        ok = false;
        break;
      }
      const Rep rep = layout_of_spec && rec.groups.empty()
                          ? rep_of_layout[static_cast<std::size_t>(rec.layout - spec.layouts.data())]
                          : positional_rep(count);
      Notes notes;
      UnitQuat q;
      const io::Layout* named = rec.groups.empty() ? rec.layout : nullptr;
      if (count == 7 && named != nullptr && named->out.size() == 7) {  // the pose by name: t, then the quaternion
        Convention pose = conv;
        pose.pose = true;
        try {
          const Pose p = decode_pose(Rep::quat, std::span<const double>(rec.values).subspan(first, count), pose, notes);
          encode_pose(Rep::quat, p, pose, values, notes);
        } catch (const InvalidValue& e) {
          errors += std::string(e.what()) + "\n";
          ok = false;
          break;
        }
        continue;
      }
      try {
        q = decode(rep, std::span<const double>(rec.values).subspan(first, count), conv, notes);
      } catch (const InvalidValue& e) {
        errors += std::string(e.what()) + "\n";
        ok = false;
        break;
      }
      if (!(std::abs(norm(q) - 1) < 1e-12)) broken("decode gave a quaternion that is not unit", std::string(data));
      for (const RepInfo& row : readable_reps()) {
        const Rep r = row.rep;
        other.clear();
        encode(r, q, conv, other, notes);
        for (double v : other) {
          if (!std::isfinite(v)) broken("encode wrote a number that is not finite", std::string(data));
        }
      }
      encode(rep, q, conv, values, notes);
      // The same values as a pose (--pose), where their count is one: a unit rotation, a
      // finite translation, every representation finite, the translation copied exactly.
      Convention pose = conv;
      pose.pose = true;
      const std::span<const double> pv = std::span<const double>(rec.values).subspan(first, count);
      for (const RepInfo& row : readable_reps()) {
        const Rep r = row.rep;
        if (!takes_count(r, count, pose)) continue;
        Pose p;
        try {
          p = decode_pose(r, pv, pose, notes);
        } catch (const InvalidValue&) {
          continue;
        }
        if (!(std::abs(norm(p.q) - 1) < 1e-12) || !std::isfinite(p.t.x) || !std::isfinite(p.t.y) || !std::isfinite(p.t.z)) {
          broken("decode_pose gave a pose that is not a unit rotation and a finite translation", std::string(data));
        }
        for (const RepInfo& written : reps()) {
          const Rep w = written.rep;
          other.clear();
          encode_pose(w, p, pose, other, notes);
          for (double v : other) {
            if (!std::isfinite(v)) broken("encode_pose wrote a number that is not finite", std::string(data));
          }
          if (w != Rep::mat && !(other[0] == p.t.x && other[1] == p.t.y && other[2] == p.t.z)) {
            broken("encode_pose changed the translation", std::string(data));
          }
          // The default output's cleaning moves each value by at most 2^-47 of its scale.
          const std::vector<Scale> scales = value_scales(w, pose);
          std::vector<double> cleaned = other;
          io::Cleaner(scales).apply(cleaned);
          double squares = 0;
          for (std::size_t i = 0; i < other.size(); ++i) {
            if (scales[i].kind == Scale::Kind::vector) squares += other[i] * other[i];
          }
          for (std::size_t i = 0; i < other.size(); ++i) {
            const double size = scales[i].kind == Scale::Kind::vector ? std::sqrt(squares) : scales[i].size;
            if (!(std::abs(cleaned[i] - other[i]) <= std::ldexp(size, -47))) {
              broken("cleaning moved a value by more than 2^-47 of its scale", std::string(data));
            }
          }
        }
      }
    }
    if (!ok) continue;
    for (int k = 0; k < 4; ++k) {
      const std::size_t before = lane.outputs[k].buffer().size();
      try {
        lane.writers[k]->write(rec, values);
        ++lane.written[k];
      } catch (const io::RecordRejected& e) {
        if (lane.outputs[k].buffer().size() != before) broken("a rejected record was partly written", std::string(data));
        errors += std::string(e.what()) + "\n";
      }
    }
  }
}

Run convert(std::string_view data, std::size_t chunk, bool blocks) {
  std::vector<Rep> rep_of_layout;
  io::InputSpec spec = make_spec(rep_of_layout);
  // The input's length picks the --columns of the run (none, positions, or names), so
  // that every reader path is fuzzed; both chunkings see the same.
  if (data.size() % 4 == 1) spec.groups = {{{}, {2, 3, 4, 5}, {}}, {{}, {9, 8, 7, 6}, {}}};
  if (data.size() % 4 == 2) spec.groups = {{{"qx", "qy", "qz", "qw"}, {}, {}}};
  if (data.size() % 8 == 6) spec.groups = {{{"t", "q", "s"}, {}, {}}};  // an array among numbers
  if (data.size() % 4 == 3) spec.groups = {{{"pose.q"}, {}, {}}, {{"o.x", "o.y", "o.z", "o.w"}, {}, {}}};
  spec.accepts = [](std::size_t n) { return n == 3 || n == 4 || n == 9 || n == 16; };
  Run run;
  try {
    io::resolve_columns(spec);  // (as the driver does: names of a family in its order)
  } catch (const io::NameError& e) {
    run.errors += std::string(e.what()) + "\n";
    return run;
  }
  test::ChunkSource src(data, chunk);
  io::LineInput in(src, "fuzz");
  const std::string format = ORIENT_FUZZ_FORMAT;
  const io::Format f = format == "detect" ? io::detect_format(in) : *io::parse_format(format);
  if (f == io::Format::csv) spec.delimiter = io::detect_delimiter(in);
  const std::unique_ptr<io::Reader> reader = io::make_reader(f, in, spec);

  Lane lane;
  for (int k = 0; k < 4; ++k) lane.writers[k] = io::make_writer(static_cast<io::Format>(k), lane.outputs[k], -1);
  if (!blocks) {
    pump(*reader, lane, run.errors, spec, rep_of_layout, data, [] { return false; });
  } else if (pump(*reader, lane, run.errors, spec, rep_of_layout, data, [&] {
               return lane.written[0] > 0 && lane.written[1] > 0 && lane.written[2] > 0 && lane.written[3] > 0 &&
                      reader->fork(in) != nullptr;
             }) == Stop::enough) {
    // As --threads: the rest in blocks of whole records (a few bytes each), on two threads,
    // each block read by a fork of the reader and written by forks of the writers.
    io::BlockPlan plan;
    plan.threads = 2;
    plan.block_bytes = 1 + data.size() % 13;
    plan.record_end = [&](std::string_view b) { return reader->record_end(b); };
    plan.worker = [&]() -> std::function<void(io::Block&)> {
      return [&](io::Block& b) {
        io::StringSource bytes(std::move(b.bytes));
        io::LineInput lines(bytes, "fuzz", b.first_line);
        const std::unique_ptr<io::Reader> r = reader->fork(lines);
        if (r == nullptr) broken("a reader that forked once does not fork again", std::string(data));
        Lane mine;
        for (int k = 0; k < 4; ++k) mine.writers[k] = lane.writers[k]->fork(mine.outputs[k]);
        std::string errors;
        b.status = pump(*r, mine, errors, spec, rep_of_layout, data, [] { return false; }) == Stop::names ? 2 : 0;
        b.said.push_back({false, std::move(errors)});
        for (int k = 0; k < 4; ++k) b.said.push_back({false, std::move(mine.outputs[k].buffer())});
      };
    };
    plan.deliver = [&](io::Block& b) {
      if (b.stopped) std::rethrow_exception(b.stopped);
      run.errors += b.said[0].line;
      for (int k = 0; k < 4; ++k) lane.outputs[k].buffer() += b.said[1 + static_cast<std::size_t>(k)].line;
      return b.status == 0;
    };
    io::BlockRest rest = io::run_blocks(src, in.take_buffered(), in.next_line_number(), plan);
    if (!rest.stopped && !rest.cut) {  // a line without end: the rest on this thread
      io::StringSource tail(std::move(rest.bytes), &src);
      io::LineInput lines(tail, "fuzz", rest.first_line);
      pump(*reader->fork(lines), lane, run.errors, spec, rep_of_layout, data, [] { return false; });
    }
  }
  for (int k = 0; k < 4; ++k) {
    lane.writers[k]->finish();
    run.out[k] = lane.outputs[k].buffer();
  }
  return run;
}

void check_numbers(const nlohmann::json& j, const std::string& text) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) broken("JSON output holds a number no reader can hold", text);
  if (j.is_structured()) {
    for (const auto& e : j) check_numbers(e, text);
  }
}

void check_json(const std::string& text, bool document) {
  try {
    if (document) {
      const nlohmann::json j = nlohmann::json::parse(text);
      if (!j.is_array()) broken("the JSON document is not an array", text);
      check_numbers(j, text);
      return;
    }
    std::size_t at = 0;
    while (at < text.size()) {
      const std::size_t nl = text.find('\n', at);
      if (nl == std::string::npos) broken("a JSON Lines record without its newline", text);
      check_numbers(nlohmann::json::parse(text.substr(at, nl - at)), text);
      at = nl + 1;
    }
  } catch (const nlohmann::json::exception& e) {
    broken(e.what(), text);
  }
}

// RFC 4180, counted independently of orient's reader: every row has the first's fields.
void check_csv(const std::string& text) {
  std::size_t fields = 1, expected = 0;
  bool quoted = false, first_row = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        ++i;
      } else if (c == '"') {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      ++fields;
    } else if (c == '\n') {
      if (!first_row && fields != expected) broken("a CSV row with another field count", text);
      expected = fields;
      first_row = false;
      fields = 1;
    }
  }
  if (quoted) broken("a CSV quote left open", text);
  if (!text.empty() && text.back() != '\n') broken("a CSV row without its newline", text);
}

// Text is numbers, or with --columns, the other tokens passed through: never blank.
void check_text(const std::string& text, bool numbers_only) {
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find_first_of(" \n", at);
    if (end == std::string::npos) broken("a text line without its newline", text);
    if (end == at && !numbers_only) broken("an empty text token", text);
    if (end > at) {
      const std::optional<double> v = io::parse_number(std::string_view(text).substr(at, end - at));
      if (numbers_only && (!v || !std::isfinite(*v))) broken("text output that is not a finite number", text);
    }
    at = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const Run whole = convert(bytes, 1 << 16, false);
  check_csv(whole.out[0]);
  check_json(whole.out[1], false);
  check_json(whole.out[2], true);
  check_text(whole.out[3], size % 4 == 0);
  const Run bytewise = convert(bytes, 1, false);
  for (int k = 0; k < 4; ++k) {
    if (bytewise.out[k] != whole.out[k]) broken("one byte at a time gives another output", whole.out[k]);
  }
  if (bytewise.errors != whole.errors) {
    broken("one byte at a time gives other errors", whole.errors + "---\n" + bytewise.errors);
  }
  // In blocks of a few bytes on two threads (--threads), from pieces of three bytes.
  const Run blocks = convert(bytes, 3, true);
  for (int k = 0; k < 4; ++k) {
    if (blocks.out[k] != whole.out[k]) broken("blocks on threads give another output", whole.out[k] + "---\n" + blocks.out[k]);
  }
  if (blocks.errors != whole.errors) broken("blocks on threads give other errors", whole.errors + "---\n" + blocks.errors);
  return 0;
}
