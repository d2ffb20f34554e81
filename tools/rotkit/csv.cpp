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

namespace {
// The end of the raw field that starts at p (the delimiter after it, or `end`): a field that
// starts with '"' runs to its closing quote ("" is a quote inside), then on to the delimiter.
const char* field_end(const char* p, const char* end, char delimiter) {
  if (p < end && *p == '"') {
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
  return d ? static_cast<const char*>(d) : end;
}

// Characters that print as nothing or reorder the text around them: shown by their code point.
bool is_invisible(char32_t c) {
  return (c >= 0x80 && c <= 0x9f) || c == 0xad || c == 0x61c || c == 0x180e || (c >= 0x200b && c <= 0x200f) ||
         (c >= 0x2028 && c <= 0x202e) || (c >= 0x2060 && c <= 0x206f) || c == 0xfeff ||
         (c >= 0xfff9 && c <= 0xfffb) || (c >= 0xe0000 && c <= 0xe007f);
}

// The length of the well-formed UTF-8 sequence at s[i] (RFC 3629: no overlong form, no
// surrogate, at most U+10FFFF) and its code point; 0 if there is none.
std::size_t utf8_sequence(std::string_view s, std::size_t i, char32_t& cp) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t len = 0;
  if (c < 0x80) {
    cp = c;
    return 1;
  }
  if (c >= 0xc2 && c <= 0xdf) {
    len = 2, cp = c & 0x1f;
  } else if (c >= 0xe0 && c <= 0xef) {
    len = 3, cp = c & 0x0f;
  } else if (c >= 0xf0 && c <= 0xf4) {
    len = 4, cp = c & 0x07;
  } else {
    return 0;
  }
  if (len > s.size() - i) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (b & 0x3f);
  }
  if (len == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff))) return 0;
  if (len == 4 && (cp < 0x10000 || cp > 0x10ffff)) return 0;
  return len;
}
}  // namespace

std::string escaped(std::string_view s, std::size_t max_bytes) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(std::min(s.size(), max_bytes) + 16);
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const std::size_t len = utf8_sequence(s, i, cp);
    if (s.size() > max_bytes && i + std::max<std::size_t>(len, 1) > max_bytes) {
      out += "... (" + std::to_string(s.size()) + " bytes)";
      break;
    }
    const auto c = static_cast<unsigned char>(s[i]);
    if (len == 0 || (len == 1 && (c < 0x20 || c == 0x7f))) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
      i += 1;
      continue;
    }
    if (c == '\\') {
      out += "\\\\";
    } else if (len > 1 && is_invisible(cp)) {
      std::string digits;
      for (char32_t v = cp; v != 0 || digits.size() < 4; v >>= 4) digits.insert(digits.begin(), hex[v & 15]);
      out += "\\u{" + digits + "}";
    } else {
      out.append(s.data() + i, len);
    }
    i += len;
  }
  return out;
}

std::size_t split_fields(std::string_view line, char delimiter, std::string_view* fields, std::size_t capacity) {
  std::size_t n = 0;
  const char* p = line.data();
  const char* const end = p + line.size();
  while (n < capacity) {
    const char* const e = field_end(p, end, delimiter);
    fields[n++] = std::string_view(p, static_cast<std::size_t>(e - p));
    if (e == end) break;
    p = e + 1;  // past the delimiter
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
    s += " (" + escaped(header.names[index]) + ")";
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
        throw usage_error(flag + ": '" + escaped(t) + "' is a column name, but the input has no header (--no-header); " +
                          "give 1-based column numbers");
      std::string names;
      for (std::size_t i = 0; i < header.names.size() && i < 12; ++i) names += (i ? ", " : "") + escaped(header.names[i]);
      if (header.names.size() > 12) names += ", ...";
      throw usage_error(flag + ": no column '" + escaped(t) + "' in the header (its columns: " + names +
                        "); give a name from the header or a 1-based column number");
    }
    std::size_t index = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), index);
    const bool fits = r.ec == std::errc();  // digits only: the one failure is a number beyond size_t
    if (fits && index == 0)
      throw usage_error(flag + ": column number '" + t + "' is out of range; columns are numbered from 1");
    if (header.present && (!fits || index > header.names.size()))
      throw usage_error(flag + ": column " + t + " does not exist; the header has " +
                        std::to_string(header.names.size()) + " columns");
    // Without a header a row that lacks the column is that row's error; but no line has more
    // than max_fields fields, so a larger number is a mistake in the command line.
    if (!fits || index > max_fields)
      throw usage_error(flag + ": column " + t + " cannot exist: a line is at most " +
                        std::to_string(max_line_bytes >> 20) + " MiB long, so it has at most " +
                        std::to_string(max_fields) + " fields");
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
    throw usage_error("'" + escaped(path) + "' is a directory; give a CSV file (or - for standard input)");
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw usage_error("cannot open '" + escaped(path) + "': " + std::strerror(errno));
  owned_ = true;
  if (S_ISREG(st.st_mode)) size_ = static_cast<std::uint64_t>(st.st_size);
}

InputFile::~InputFile() {
  if (owned_) std::fclose(file_);
}

// ---- LineBlockReader ---------------------------------------------------------------------

namespace {
[[noreturn]] void line_too_long(const char* which) {
  throw invalid_input_error(std::string(which) + " is longer than " + std::to_string(max_line_bytes >> 20) +
                            " MiB; is this a CSV file (with line ends)?");
}

// Refuses a line of s longer than max_line_bytes (without its line end). Only a block longer
// than that can hold one, so the common block is not scanned.
void check_line_lengths(std::string_view s) {
  if (s.size() <= max_line_bytes) return;
  for (std::size_t start = 0; start < s.size();) {
    std::size_t nl = s.find('\n', start);
    if (nl == std::string_view::npos) nl = s.size();
    std::size_t len = nl - start;
    if (len > 0 && s[nl - 1] == '\r') --len;
    if (len > max_line_bytes) line_too_long("a line of the input");
    start = nl + 1;
  }
}
}  // namespace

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

// Called once, when buf holds the first line whole (or all of a shorter input): a byte order
// mark can only be at its start, so the three bytes are there unless the line is shorter.
void LineBlockReader::drop_bom(std::string& buf) {
  if (!at_start_) return;
  at_start_ = false;
  if (buf.compare(0, 3, "\xEF\xBB\xBF") == 0) buf.erase(0, 3);
}

bool LineBlockReader::read_first_line(std::string& line) {
  std::string block = std::move(carry_);
  carry_.clear();
  std::size_t nl = block.find('\n');
  while (nl == std::string::npos && !eof_) {
    const std::size_t from = block.size();
    fill(block, std::max<std::size_t>(block_bytes_ / 16, 65536));
    if (block.size() > max_line_bytes + 4) line_too_long("line 1");  // + a BOM and a '\r'
    nl = block.find('\n', from);
  }
  drop_bom(block);
  if (block.empty()) return false;
  nl = block.find('\n');
  const std::size_t end = nl == std::string::npos ? block.size() : nl;
  line.assign(block, 0, end);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.size() > max_line_bytes) line_too_long("line 1");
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
    if (block.size() > max_line_bytes + 4) line_too_long("a line of the input");  // + a BOM and a '\r'
    const std::size_t f = block.find('\n', from);
    if (f != std::string::npos) last = block.rfind('\n');
  }
  if (at_start_) {
    drop_bom(block);
    last = block.rfind('\n');
  }
  if (block.empty()) return false;
  if (last == std::string::npos || (eof_ && last + 1 < block.size())) {
    block += '\n';  // the last line has no line end
    last = block.size() - 1;
  }
  carry_.assign(block, last + 1, std::string::npos);
  block.resize(last + 1);
  check_line_lengths(block);
  return true;
}

// ---- RowExtractor ------------------------------------------------------------------------

RowExtractor::RowExtractor(const Dialect& d, std::vector<std::size_t> value_columns,
                           std::vector<std::size_t> kept_columns)
    : dialect_(d), values_(std::move(value_columns)), kept_(std::move(kept_columns)) {
  wanted_ = values_;
  wanted_.insert(wanted_.end(), kept_.begin(), kept_.end());
  std::sort(wanted_.begin(), wanted_.end());
  wanted_.erase(std::unique(wanted_.begin(), wanted_.end()), wanted_.end());
  for (const auto* cols : {&values_, &kept_})
    for (const std::size_t c : *cols)
      slot_.push_back(static_cast<std::size_t>(std::lower_bound(wanted_.begin(), wanted_.end(), c) - wanted_.begin()));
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
  const std::size_t nw = wanted_.size();
  std::vector<std::string_view> got(nw);  // the selected fields of a line, in column order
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
    // The line's fields up to its last selected column (or its end); got[0, found) are the
    // selected columns the line has.
    std::size_t found = 0;
    {
      const char* q = text.data();
      const char* const qe = q + text.size();
      for (std::size_t field = 0; found < nw; ++field) {
        const char* const fe = field_end(q, qe, dialect_.delimiter);
        if (field == wanted_[found]) got[found++] = std::string_view(q, static_cast<std::size_t>(fe - q));
        if (fe == qe) break;
        q = fe + 1;
      }
    }
    std::uint8_t status = 0;
    std::int32_t bad = -1;
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t w = slot_[j];
      double v = std::numeric_limits<double>::quiet_NaN();
      RowStatus s = RowStatus::missing_column;
      if (w < found) s = read_number_field(got[w], v);
      if (s != RowStatus::ok) {
        v = std::numeric_limits<double>::quiet_NaN();
        if (status == 0) status = static_cast<std::uint8_t>(s), bad = static_cast<std::int32_t>(j);
      }
      t.values.push_back(v);
    }
    for (std::size_t j = 0; j < nk; ++j) {
      const std::size_t w = slot_[k + j];
      if (w < found) {
        t.kept.push_back(got[w]);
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
