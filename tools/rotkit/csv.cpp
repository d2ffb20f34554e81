// rotkit command-line tool — CSV / TSV reading and writing (csv.hpp).
#include "csv.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "common.hpp"

namespace rotkit::cli::csv {

char parse_delimiter(const std::string& text) {
  if (text == "tab" || text == "\t") return '\t';
  if (text == "," || text == ";" || text == "|") return text[0];
  throw usage_error("--delimiter: '" + text + "' is not a delimiter; expected ',' (CSV), 'tab' (TSV), ';' or '|'");
}

const char* row_status_name(std::uint8_t code) {
  switch (code) {
    case static_cast<std::uint8_t>(RowStatus::missing_column): return "missing_column";
    case static_cast<std::uint8_t>(RowStatus::not_a_number): return "not_a_number";
    case static_cast<std::uint8_t>(RowStatus::too_large): return "too_large";
    default: return nullptr;
  }
}

std::size_t split_fields(std::string_view line, char delimiter, std::string_view* fields, std::size_t max_fields) {
  std::size_t n = 0;
  const char* p = line.data();
  const char* const end = p + line.size();
  while (n < max_fields) {
    const char* const start = p;
    if (p < end && *p == '"') {
      // A quoted field: up to the closing quote ("" is a quote inside), then on to the delimiter.
      for (++p; p < end; ++p) {
        if (*p != '"') continue;
        if (p + 1 < end && p[1] == '"') {
          ++p;
        } else {
          ++p;
          break;
        }
      }
    }
    const void* d = p < end ? std::memchr(p, delimiter, static_cast<std::size_t>(end - p)) : nullptr;
    p = d ? static_cast<const char*>(d) : end;
    fields[n++] = std::string_view(start, static_cast<std::size_t>(p - start));
    if (p == end) break;
    ++p;  // the delimiter
  }
  return n;
}

std::vector<std::string_view> split_all(std::string_view line, char delimiter) {
  std::vector<std::string_view> out(static_cast<std::size_t>(std::count(line.begin(), line.end(), delimiter)) + 1);
  out.resize(split_fields(line, delimiter, out.data(), out.size()));
  return out;
}

namespace {
bool is_space(char c) { return c == ' ' || c == '\t'; }
std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}
}  // namespace

std::string unquote(std::string_view raw) {
  const std::string_view t = trim(raw);
  if (t.size() < 2 || t.front() != '"' || t.back() != '"') return std::string(t);
  std::string out;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    out += t[i];
    if (t[i] == '"' && i + 2 < t.size() && t[i + 1] == '"') ++i;
  }
  return out;
}

RowStatus read_number_field(std::string_view raw, double& value) {
  std::string_view s = raw;
  // The common case, a bare number, goes straight to the reader; spaces and quotes are rare.
  if (!s.empty() && (is_space(s.front()) || is_space(s.back()) || s.front() == '"')) {
    s = trim(s);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  }
  switch (read_number(s, value)) {
    case NumberStatus::ok: return RowStatus::ok;
    case NumberStatus::too_large: return RowStatus::too_large;
    case NumberStatus::not_a_number: break;
  }
  return RowStatus::not_a_number;
}

Header Header::parse(std::string_view line, char delimiter) {
  Header h;
  h.present = true;
  for (const std::string_view f : split_all(line, delimiter)) {
    h.raw.emplace_back(f);
    h.names.push_back(unquote(f));
  }
  return h;
}

std::string column_label(std::size_t index, const Header& header) {
  std::string s = "column " + std::to_string(index + 1);
  if (header.present && index < header.names.size() && !header.names[index].empty())
    s += " (" + header.names[index] + ")";
  return s;
}

std::vector<std::size_t> resolve_columns(const std::vector<std::string>& tokens, const Header& header,
                                         const std::string& flag) {
  std::vector<std::size_t> out;
  for (const std::string& t : tokens) {
    if (t.empty()) throw usage_error(flag + ": empty column in the list (columns are separated by single commas)");
    if (header.present) {
      const auto n = static_cast<std::size_t>(std::count(header.names.begin(), header.names.end(), t));
      if (n > 1)
        throw usage_error(flag + ": the header names " + std::to_string(n) + " columns '" + t +
                          "'; pick one by its 1-based index");
      if (n == 1) {
        out.push_back(static_cast<std::size_t>(std::find(header.names.begin(), header.names.end(), t) -
                                               header.names.begin()));
        continue;
      }
    }
    const bool digits = std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits) {
      if (!header.present)
        throw usage_error(flag + ": '" + t + "' is a column name, but the input has no header (--no-header); " +
                          "give 1-based column numbers");
      std::string names;
      for (std::size_t i = 0; i < header.names.size() && i < 12; ++i) names += (i ? ", " : "") + header.names[i];
      if (header.names.size() > 12) names += ", ...";
      throw usage_error(flag + ": no column '" + t + "' in the header (its columns: " + names +
                        "); give a name from the header or a 1-based column number");
    }
    std::size_t index = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), index);
    if (r.ec != std::errc() || index == 0)
      throw usage_error(flag + ": column number '" + t + "' is out of range; columns are numbered from 1");
    if (header.present && index > header.names.size())
      throw usage_error(flag + ": column " + t + " does not exist; the header has " +
                        std::to_string(header.names.size()) + " columns");
    out.push_back(index - 1);
  }
  return out;
}

// ---- InputFile ---------------------------------------------------------------------------

InputFile::InputFile(const std::string& path) {
  struct stat st {};
  if (path == "-") {
    file_ = stdin;
    if (::fstat(STDIN_FILENO, &st) == 0 && S_ISREG(st.st_mode)) size_ = static_cast<std::uint64_t>(st.st_size);
    return;
  }
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw usage_error("'" + path + "' is a directory; give a CSV file (or - for standard input)");
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw usage_error("cannot open '" + path + "': " + std::strerror(errno));
  owned_ = true;
  if (S_ISREG(st.st_mode)) size_ = static_cast<std::uint64_t>(st.st_size);
}

InputFile::~InputFile() {
  if (owned_) std::fclose(file_);
}

// ---- LineBlockReader ---------------------------------------------------------------------

namespace {
constexpr std::size_t max_line_bytes = std::size_t(256) << 20;
}

std::size_t LineBlockReader::fill(std::string& buf, std::size_t want) {
  const std::size_t old = buf.size();
  buf.resize(old + want);
  std::size_t got = 0;
  while (got < want && !eof_) {
    const std::size_t r = std::fread(&buf[old + got], 1, want - got, in_);
    got += r;
    if (r == 0) {
      if (std::ferror(in_)) {
        buf.resize(old + got);
        throw cli_error(exit_io, std::string("reading the input failed: ") + std::strerror(errno));
      }
      eof_ = true;
    }
  }
  buf.resize(old + got);
  bytes_ += got;
  return got;
}

bool LineBlockReader::read_first_line(std::string& line) {
  std::string block = std::move(carry_);
  carry_.clear();
  std::size_t nl = block.find('\n');
  while (nl == std::string::npos && !eof_) {
    const std::size_t from = block.size();
    fill(block, std::max<std::size_t>(block_bytes_ / 16, 65536));
    if (block.size() > max_line_bytes)
      throw invalid_input_error("line 1 is longer than " + std::to_string(max_line_bytes >> 20) +
                                " MiB; is this a CSV file (with line ends)?");
    nl = block.find('\n', from);
  }
  if (block.empty()) return false;
  const std::size_t end = nl == std::string::npos ? block.size() : nl;
  line.assign(block, 0, end);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
  carry_ = nl == std::string::npos ? std::string() : block.substr(nl + 1);
  return true;
}

bool LineBlockReader::next(std::string& block) {
  // The caller's buffer is reused (no allocation once it has grown to a block).
  block.assign(carry_);
  if (block.capacity() < block_bytes_ + 4096) block.reserve(block_bytes_ + 4096);
  if (block.size() < block_bytes_ && !eof_) fill(block, block_bytes_ - block.size());
  std::size_t last = block.rfind('\n');
  while (last == std::string::npos && !eof_) {
    // A line longer than a block: read on until its end.
    const std::size_t from = block.size();
    fill(block, block_bytes_);
    if (block.size() > max_line_bytes)
      throw invalid_input_error("a line of the input is longer than " + std::to_string(max_line_bytes >> 20) +
                                " MiB; is this a CSV file (with line ends)?");
    const std::size_t f = block.find('\n', from);
    if (f != std::string::npos) last = block.rfind('\n');
  }
  if (block.empty()) return false;
  if (last == std::string::npos || (eof_ && last + 1 < block.size())) {
    block += '\n';  // the last line has no line end
    last = block.size() - 1;
  }
  carry_.assign(block, last + 1, std::string::npos);
  block.resize(last + 1);
  return true;
}

// ---- RowExtractor ------------------------------------------------------------------------

RowExtractor::RowExtractor(const Dialect& d, std::vector<std::size_t> value_columns,
                           std::vector<std::size_t> kept_columns)
    : dialect_(d), values_(std::move(value_columns)), kept_(std::move(kept_columns)) {
  for (const std::size_t c : values_) fields_needed_ = std::max(fields_needed_, c + 1);
  for (const std::size_t c : kept_) fields_needed_ = std::max(fields_needed_, c + 1);
}

void RowExtractor::extract(std::string_view block, RowTable& t) const {
  const std::size_t k = values_.size(), nk = kept_.size();
  const std::size_t guess = block.size() / 32 + 16;
  t.rows = 0;
  t.lines = 0;
  for (auto* v : {&t.line}) v->clear(), v->reserve(guess);
  t.values.clear();
  t.values.reserve(guess * k);
  t.status.clear();
  t.status.reserve(guess);
  t.bad_field.clear();
  t.bad_field.reserve(guess);
  t.kept.clear();
  t.kept.reserve(guess * nk);
  t.text.clear();
  t.text.reserve(guess);
  std::vector<std::string_view> fields(std::max<std::size_t>(fields_needed_, 1));
  const char* p = block.data();
  const char* const end = p + block.size();
  std::size_t line = 0;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (!nl) nl = end;  // blocks end in '\n'; a caller's string may not
    const char* e = nl;
    if (e > p && e[-1] == '\r') --e;
    const std::size_t this_line = line++;
    const char* const start = p;
    p = nl + 1;
    if (e == start) continue;  // an empty line is not a row
    const std::string_view text(start, static_cast<std::size_t>(e - start));
    const std::size_t nf = split_fields(text, dialect_.delimiter, fields.data(), fields.size());
    std::uint8_t status = 0;
    std::int32_t bad = -1;
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t c = values_[j];
      double v = std::numeric_limits<double>::quiet_NaN();
      RowStatus s = RowStatus::missing_column;
      if (c < nf) s = read_number_field(fields[c], v);
      if (s != RowStatus::ok) {
        v = std::numeric_limits<double>::quiet_NaN();
        if (status == 0) status = static_cast<std::uint8_t>(s), bad = static_cast<std::int32_t>(j);
      }
      t.values.push_back(v);
    }
    for (std::size_t j = 0; j < nk; ++j) {
      const std::size_t c = kept_[j];
      if (c < nf) {
        t.kept.push_back(fields[c]);
      } else {
        t.kept.emplace_back();
        if (status == 0)
          status = static_cast<std::uint8_t>(RowStatus::missing_column), bad = static_cast<std::int32_t>(k + j);
      }
    }
    t.line.push_back(static_cast<std::uint32_t>(this_line));
    t.status.push_back(status);
    t.bad_field.push_back(bad);
    t.text.push_back(text);
    ++t.rows;
  }
  t.lines = line;
}

void append_number(std::string& out, double x) {
  if (std::isnan(x)) {
    out += "nan";
    return;
  }
  if (x == 0) x = 0;  // -0 as 0, as everywhere in rotkit's output
  char buf[32];  // at most 24 characters: "-2.2250738585072014e-308"
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

}  // namespace rotkit::cli::csv
