// libFuzzer target: the CSV layer of `rotkit batch` (tools/rotkit/csv.hpp) on arbitrary bytes.
//
// Input: a byte choosing the delimiter, the block size and whether a column beyond every line
// is kept too, two bytes choosing value and kept columns, then the file's bytes.
// Invariants (csv.hpp's file comment):
//  - LineBlockReader hands out blocks of whole lines whose concatenation is the input without
//    a leading UTF-8 byte order mark (plus a final '\n' where the input does not end in one),
//    each ending in '\n';
//  - RowExtractor makes one row per non-empty line, in order, with the line's index; every
//    kept field is a view into the block, on that row's line, without its line end;
//  - a row with status ok has, for each value column, the number that read_number gives for
//    that field (trimmed, unquoted) — bit for bit; a row with a RowStatus names a selected
//    column; an unreadable value is NaN; a kept column beyond the line is empty and makes the
//    row missing_column;
//  - escaped() of every line is valid UTF-8 without control bytes (so no message it goes into
//    can be cut or garbled), and is shortened only for lines longer than its limit.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common.hpp"
#include "csv.hpp"
#include "fuzz_common.hpp"

using rotkit::cli::csv::LineBlockReader;
using rotkit::cli::csv::RowExtractor;
using rotkit::cli::csv::RowStatus;
using rotkit::cli::csv::RowTable;

namespace {
// RFC 3629: no overlong form, no surrogate, at most U+10FFFF.
bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = c < 0x80 ? 1 : c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    if (len == 0 || len > s.size() - i) return false;
    std::uint32_t cp = len == 1 ? c : c & (0x7f >> len);
    for (std::size_t k = 1; k < len; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if ((b & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (b & 0x3f);
    }
    if ((len == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff))) || (len == 4 && (cp < 0x10000 || cp > 0x10ffff)))
      return false;
    i += len;
  }
  return true;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Reader in(data, size);
  const uint8_t mode = in.byte();
  const char delimiters[] = {',', '\t', ';', '|'};
  const char delim = delimiters[mode & 3];
  const std::size_t block_bytes = std::size_t(1) << ((mode >> 2) & 15);  // 1 B .. 32 KiB
  const uint8_t sel_values = in.byte(), sel_kept = in.byte();
  const std::string text = in.rest();
  if (text.size() > 1 << 16) return 0;

  // Blocks of whole lines, from a stream of the bytes.
  std::FILE* f = fmemopen(const_cast<char*>(text.data()), text.size(), "rb");
  if (text.empty() || !f) {
    if (f) std::fclose(f);
    return 0;
  }
  LineBlockReader reader(f, block_bytes);
  std::string all, block;
  std::vector<std::string> blocks;
  while (reader.next(block)) {
    if (block.empty() || block.back() != '\n') fuzz::fail("a block does not end in a line end", block);
    all += block;
    blocks.push_back(block);
  }
  std::fclose(f);
  const std::string body = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text;
  const std::string expect = body.empty() || body.back() == '\n' ? body : body + "\n";
  if (all != expect) fuzz::fail("the blocks are not the input", all);

  std::vector<std::size_t> values, kept;
  for (int j = 0; j < 1 + (sel_values & 3); ++j) values.push_back(static_cast<std::size_t>((sel_values >> (2 + j)) & 7));
  for (int j = 0; j < (sel_kept & 3); ++j) kept.push_back(static_cast<std::size_t>((sel_kept >> (2 + 2 * j)) & 3));
  const std::size_t far = (mode & 0x40) ? std::size_t(100000000) + (mode >> 7) : 0;  // no line has it
  if (far) kept.push_back(far);
  const RowExtractor extractor({delim, false}, values, kept);
  RowTable t;
  for (const std::string& b : blocks) {
    extractor.extract(b, t);
    // the non-empty lines of the block, independently
    std::vector<std::pair<std::size_t, std::string_view>> lines;
    std::size_t start = 0, index = 0;
    while (start < b.size()) {
      std::size_t end = b.find('\n', start);
      std::string_view line(b.data() + start, end - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (!line.empty()) lines.emplace_back(index, line);
      ++index;
      start = end + 1;
    }
    if (t.rows != lines.size() || t.lines != index) fuzz::fail("rows are not the non-empty lines", b);
    for (std::size_t i = 0; i < t.rows; ++i) {
      if (t.line[i] != lines[i].first || t.text[i] != lines[i].second) fuzz::fail("a row is not its line", b);
      const std::vector<std::string_view> fields = rotkit::cli::csv::split_all(t.text[i], delim);
      for (std::size_t j = 0; j < kept.size(); ++j) {
        const std::string_view k = t.kept[i * kept.size() + j];
        if (kept[j] < fields.size() && k != fields[kept[j]]) fuzz::fail("a kept field is not the field", b);
        if (!k.empty() && (k.data() < t.text[i].data() || k.data() + k.size() > t.text[i].data() + t.text[i].size()))
          fuzz::fail("a kept field is outside its line", b);
      }
      if (far && (!t.kept[i * kept.size() + kept.size() - 1].empty() || t.status[i] == 0))
        fuzz::fail("a column beyond the line is not missing", b);
      const std::string shown = rotkit::cli::csv::escaped(t.text[i]);
      if (!valid_utf8(shown) || std::any_of(shown.begin(), shown.end(), [](char c) {
            return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
          }))
        fuzz::fail("escaped text is not printable UTF-8", shown);
      if (t.text[i].size() <= 80 && shown.find("... (") != std::string::npos && t.text[i].find("... (") == std::string::npos)
        fuzz::fail("escaped text shortened below its limit", shown);
      const std::uint8_t s = t.status[i];
      if (s != 0 && !rotkit::cli::csv::row_status_name(s)) fuzz::fail("an unknown row status", b);
      if (s != 0 && (t.bad_field[i] < 0 || static_cast<std::size_t>(t.bad_field[i]) >= values.size() + kept.size()))
        fuzz::fail("a row status names no selected column", b);
      for (std::size_t j = 0; j < values.size(); ++j) {
        const double v = t.values[i * values.size() + j];
        double expect_v = 0;
        const bool readable = values[j] < fields.size() &&
                              rotkit::cli::csv::read_number_field(fields[values[j]], expect_v) == RowStatus::ok;
        if (!readable && !std::isnan(v)) fuzz::fail("an unreadable value is not NaN", b);
        if (s == 0 && !readable) fuzz::fail("status ok with an unreadable value", b);
        if (s == 0 && std::memcmp(&v, &expect_v, sizeof v) != 0 && !(std::isnan(v) && std::isnan(expect_v)))
          fuzz::fail("a value is not the field's number", b);
      }
    }
  }
  return 0;
}
