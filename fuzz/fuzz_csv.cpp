// libFuzzer target: the CSV layer of `rotkit batch` (tools/rotkit/csv.hpp) on arbitrary bytes.
//
// Input: a byte choosing the delimiter and the block size, two bytes choosing value and kept
// columns, then the file's bytes.
// Invariants (csv.hpp's file comment):
//  - LineBlockReader hands out blocks of whole lines whose concatenation is the input (plus a
//    final '\n' where the input does not end in one), each ending in '\n';
//  - RowExtractor makes one row per non-empty line, in order, with the line's index; every
//    kept field is a view into the block, on that row's line, without its line end;
//  - a row with status ok has, for each value column, the number that read_number gives for
//    that field (trimmed, unquoted) — bit for bit; a row with a RowStatus names a selected
//    column; an unreadable value is NaN.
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
  const std::string expect = text.back() == '\n' ? text : text + "\n";
  if (all != expect) fuzz::fail("the blocks are not the input", all);

  std::vector<std::size_t> values, kept;
  for (int j = 0; j < 1 + (sel_values & 3); ++j) values.push_back(static_cast<std::size_t>((sel_values >> (2 + j)) & 7));
  for (int j = 0; j < (sel_kept & 3); ++j) kept.push_back(static_cast<std::size_t>((sel_kept >> (2 + 2 * j)) & 3));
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
