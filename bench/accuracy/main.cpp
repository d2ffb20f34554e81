// rotkit_accuracy — the accuracy report (docs/accuracy.md).
//
// Generates every family of docs/accuracy.md with a fixed seed, computes the exact rotation
// of each double input in binary128 (reference.hpp: independent of rotkit's code), runs
// rotkit and every installed peer on the same inputs, and prints a table of the worst and the
// 99.9th-percentile error per family × library. Exit status: 0 when rotkit meets every
// target, 1 when it misses one, 2 when the reference fails its self-test or on bad usage.
// Peer failures are reported, never fatal.
//
//   rotkit_accuracy [--quick] [--samples N] [--peer-samples N] [--no-python]
//                   [--python EXE] [--markdown FILE] [--keep-tmp] [--show-worst]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <unistd.h>

#include "accuracy.hpp"
#include "families.hpp"

namespace rotkit_accuracy {

const char* op_name(Op op) {
  switch (op) {
    case Op::q2m: return "q2m";
    case Op::m2q: return "m2q";
    case Op::q2m2q: return "q2m2q";
    case Op::rv2q: return "rv2q";
    case Op::rv2m: return "rv2m";
    case Op::aa2m: return "aa2m";
    case Op::q2rv: return "q2rv";
    case Op::m2rv: return "m2rv";
    case Op::e2m2e: return "e2m2e";
    case Op::q2e: return "q2e";
    case Op::m2e: return "m2e";
    case Op::slerp: return "slerp";
    case Op::nearest: return "nearest";
  }
  return "?";
}
int in_size(Op op) {
  switch (op) {
    case Op::q2m: case Op::q2m2q: case Op::q2rv: case Op::q2e: return 4;
    case Op::m2q: case Op::m2rv: case Op::m2e: case Op::nearest: return 9;
    case Op::rv2q: case Op::rv2m: case Op::e2m2e: return 3;
    case Op::aa2m: return 4;
    case Op::slerp: return 9;
  }
  return 0;
}
int out_size(Op op) {
  switch (op) {
    case Op::m2q: case Op::q2m2q: case Op::rv2q: case Op::slerp: return 4;
    case Op::q2m: case Op::rv2m: case Op::aa2m: case Op::nearest: return 9;
    case Op::q2rv: case Op::m2rv: case Op::e2m2e: case Op::q2e: case Op::m2e: return 3;
  }
  return 0;
}

namespace {
// ------------------------------------------------------------------------------ statistics
struct Cell {
  size_t count = 0, failures = 0;
  double worst = 0, p999 = 0;
};

Cell summarize(std::vector<double>& e) {
  Cell c;
  std::vector<double> v;
  v.reserve(e.size());
  for (double x : e)
    if (!std::isnan(x)) v.push_back(x);
  c.count = v.size();
  if (v.empty()) return c;
  for (double x : v)
    if (!std::isfinite(x)) ++c.failures;
  c.worst = *std::max_element(v.begin(), v.end());
  const size_t k = static_cast<size_t>(std::floor(0.999 * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  c.p999 = v[k];
  return c;
}

std::string num(double x) {
  if (std::isinf(x)) return "inf";
  if (x == 0) return "0";
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", x);
  std::string s(b);
  const auto e = s.find("e-");  // 1.1e-16 -> 1.1e-16; 1e+00 etc. kept short
  if (e != std::string::npos && s[e + 2] == '0') s.erase(e + 2, 1);
  const auto p = s.find("e+");
  if (p != std::string::npos) {
    s.erase(p + 1, 1);
    if (s[p + 1] == '0') s.erase(p + 1, 1);
  }
  return s;
}

// A '|' inside a Markdown table cell must be written '\|'.
std::string md_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|') o += '\\';
    o += c;
  }
  return o;
}

// ----------------------------------------------------------------------- Python peers
struct PyResult {
  std::vector<std::string> libs;
  // (family index, lib) -> outputs (NaN rows = failures); missing: not supported.
  std::map<std::pair<size_t, std::string>, std::vector<Output>> out;
  std::string note;
};

bool write_all(const std::string& path, const void* data, size_t bytes) {
  std::ofstream o(path, std::ios::binary);
  o.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  return static_cast<bool>(o);
}

PyResult run_python(const std::vector<Family>& fs, size_t cap, const std::string& python, const std::string& script,
                    bool keep) {
  PyResult res;
  char tmpl[] = "/tmp/rotkit_accuracy_XXXXXX";
  if (!mkdtemp(tmpl)) {
    res.note = "no temporary directory: Python peers skipped";
    return res;
  }
  const std::string dir = tmpl;
  std::ofstream man(dir + "/manifest.txt");
  for (size_t i = 0; i < fs.size(); ++i) {
    const Family& f = fs[i];
    const size_t n = std::min(cap, f.in.size());
    const int k = in_size(f.op);
    std::vector<double> buf;
    buf.reserve(n * static_cast<size_t>(k));
    for (size_t s = 0; s < n; ++s)
      for (int j = 0; j < k; ++j) buf.push_back(f.in[s][static_cast<size_t>(j)]);
    write_all(dir + "/f" + std::to_string(i) + ".in", buf.data(), buf.size() * sizeof(double));
    std::ofstream cv(dir + "/f" + std::to_string(i) + ".conv");
    for (size_t s = 0; s < n; ++s) cv << k_conventions[f.conv[s]].name << "\n";
    man << "f" << i << " " << op_name(f.op) << " " << n << " " << k << " " << out_size(f.op) << "\n";
  }
  man.close();
  const std::string cmd = python + " " + script + " " + dir + " > " + dir + "/log.txt 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream libs(dir + "/libs.txt");
  std::string line;
  while (std::getline(libs, line))
    if (!line.empty()) res.libs.push_back(line);
  if (rc != 0 || res.libs.empty()) {
    std::ifstream log(dir + "/log.txt");
    std::string all((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    res.note = "Python peers unavailable (" + python + " exit " + std::to_string(rc) + "): " + all.substr(0, 300);
  }
  for (size_t i = 0; i < fs.size(); ++i) {
    for (const std::string& lib : res.libs) {
      std::ifstream in(dir + "/f" + std::to_string(i) + "." + lib + ".out", std::ios::binary);
      if (!in) continue;
      const int k = out_size(fs[i].op);
      std::vector<Output> outs;
      double row[9];
      while (in.read(reinterpret_cast<char*>(row), static_cast<std::streamsize>(sizeof(double)) * k)) {
        Output o;
        for (int j = 0; j < k; ++j) o.v[static_cast<size_t>(j)] = row[j];
        outs.push_back(o);
      }
      res.out[{i, lib}] = std::move(outs);
    }
  }
  std::ifstream notes(dir + "/notes.txt");
  while (std::getline(notes, line)) res.note += (res.note.empty() ? "" : " ") + line;
  if (!keep) {
    const std::string rm = "rm -rf " + dir;
    if (std::system(rm.c_str()) != 0) std::fprintf(stderr, "could not remove %s\n", dir.c_str());
  } else {
    std::fprintf(stderr, "kept %s\n", dir.c_str());
  }
  return res;
}

// ------------------------------------------------------------------------------------ main
int usage() {
  std::fprintf(stderr,
               "usage: rotkit_accuracy [--quick] [--samples N] [--peer-samples N] [--python-samples N]\n"
               "                       [--no-python] [--python EXE] [--markdown FILE] [--keep-tmp] [--show-worst]\n");
  return 2;
}

}  // namespace
}  // namespace rotkit_accuracy

int main(int argc, char** argv) {
  using namespace rotkit_accuracy;
  const auto t0 = std::chrono::steady_clock::now();
  size_t n = 100000, n_peer = 20000, n_py = 20000;
  bool python = true, keep = false, show_worst = false;
  std::string python_exe = "/usr/bin/python3", markdown;
#ifdef ROTKIT_ACCURACY_PY
  std::string script = ROTKIT_ACCURACY_PY;
#else
  std::string script = "bench/accuracy/peers_py.py";
#endif
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--quick") {
      n = n_peer = n_py = 2000;
    } else if (a == "--samples") {
      n = std::strtoul(value().c_str(), nullptr, 10);
    } else if (a == "--peer-samples") {
      n_peer = std::strtoul(value().c_str(), nullptr, 10);
    } else if (a == "--python-samples") {
      n_py = std::strtoul(value().c_str(), nullptr, 10);
    } else if (a == "--no-python") {
      python = false;
    } else if (a == "--python") {
      python_exe = value();
    } else if (a == "--markdown") {
      markdown = value();
    } else if (a == "--keep-tmp") {
      keep = true;
    } else if (a == "--show-worst") {
      show_worst = true;
    } else {
      return usage();
    }
  }
  if (n == 0) return usage();
  n_peer = std::min(n_peer, n);
  n_py = std::min(n_py, n);

  const double st = self_test();
  if (!(st < 1e-28)) {
    std::fprintf(stderr, "reference self-test failed: discrepancy %g\n", st);
    return 2;
  }

  std::vector<Family> fs = build_families(n);
  for (Family& f : fs) assign_metrics(f);

  // The Python peers run as a separate process while the references are computed.
  PyResult py;
  std::thread py_thread;
  if (python) py_thread = std::thread([&] { py = run_python(fs, n_py, python_exe, script, keep); });
  const unsigned workers = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  const auto parallel = [&](const std::function<void(size_t)>& job) {
    std::atomic<size_t> next{0};
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w)
      pool.emplace_back([&] {
        for (size_t i = next++; i < fs.size(); i = next++) job(i);
      });
    for (std::thread& t : pool) t.join();
  };
  parallel([&](size_t i) { compute_refs(fs[i]); });
  if (py_thread.joinable()) py_thread.join();

  // The first `judged` columns are rotkit's (scalar API, batch engine): held to the targets.
  std::vector<CppLib> libs{rotkit_library(), rotkit_batch_library()};
  const size_t judged = libs.size();
  for (const CppLib& l : cpp_peers()) libs.push_back(l);

  std::vector<std::string> columns;
  for (const CppLib& l : libs) columns.push_back(l.name);
  for (const std::string& l : py.libs) columns.push_back(l);

  // cells[family][metric][column]
  std::vector<std::vector<std::vector<Cell>>> cells(fs.size());
  // --show-worst: the input of rotkit's worst sample per family and metric (hex floats).
  std::vector<std::vector<double>> worst_err(fs.size());
  std::vector<std::vector<size_t>> worst_at(fs.size());
  for (size_t fi = 0; fi < fs.size(); ++fi) {
    worst_err[fi].assign(fs[fi].metrics.size(), -1);
    worst_at[fi].assign(fs[fi].metrics.size(), 0);
  }
  parallel([&](size_t fi) {
    Family& f = fs[fi];
    cells[fi].assign(f.metrics.size(), std::vector<Cell>(columns.size()));
    for (size_t li = 0; li < columns.size(); ++li) {
      const bool is_rotkit = li < judged;
      std::vector<std::vector<double>> errs(f.metrics.size());
      std::vector<double> e;
      const size_t count = is_rotkit ? f.in.size() : li < libs.size() ? n_peer : n_py;
      const std::vector<Output>* pyout = nullptr;
      if (li >= libs.size()) {
        const auto it = py.out.find({fi, columns[li]});
        if (it == py.out.end()) continue;
        pyout = &it->second;
      }
      for (size_t s = 0; s < count && s < f.in.size(); ++s) {
        Output o;
        if (pyout) {
          if (s >= pyout->size()) break;
          o = (*pyout)[s];
        } else {
          try {
            if (!libs[li].eval(f.op, k_conventions[f.conv[s]], f.in[s].data(), o)) continue;
          } catch (const std::exception&) {
            o.v.fill(NAN);
          }
        }
        errors_of(f, s, o, is_rotkit, e);
        for (size_t m = 0; m < e.size(); ++m) {
          errs[m].push_back(e[m]);
          if (li == 0 && show_worst && e[m] > worst_err[fi][m]) {
            worst_err[fi][m] = e[m];
            worst_at[fi][m] = s;
          }
        }
      }
      for (size_t m = 0; m < f.metrics.size(); ++m) cells[fi][m][li] = summarize(errs[m]);
    }
  });
  bool all_met = true;
  std::vector<std::string> misses;
  for (size_t fi = 0; fi < fs.size(); ++fi) {
    const Family& f = fs[fi];
    for (size_t m = 0; m < f.metrics.size(); ++m)
      for (size_t li = 0; li < judged; ++li) {
        const Cell& c = cells[fi][m][li];
        if (c.count == 0) continue;  // the batch engine has no axis-angle or nearest
        if (f.metrics[m].target >= 0 && (c.failures > 0 || c.worst > f.metrics[m].target)) {
          all_met = false;
          misses.push_back(columns[li] + ": " + f.name + " / " + f.metrics[m].label + ": " + num(c.worst) + " > " +
                           num(f.metrics[m].target));
        }
      }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string t;
  t += "| family | metric | target | ";
  for (const std::string& c : columns) t += c + " | ";
  t += "\n|---|---|---|";
  for (size_t i = 0; i < columns.size(); ++i) t += "---|";
  t += "\n";
  for (size_t fi = 0; fi < fs.size(); ++fi) {
    const Family& f = fs[fi];
    for (size_t m = 0; m < f.metrics.size(); ++m) {
      const Metric& mt = f.metrics[m];
      t += "| " + (m == 0 ? md_escape(f.name) : std::string("")) + " | " + md_escape(mt.label) + " | " +
           (mt.target >= 0 ? "≤ " + num(mt.target) : "") + " | ";
      for (size_t li = 0; li < columns.size(); ++li) {
        const Cell& c = cells[fi][m][li];
        if (c.count == 0) {
          t += "— | ";
          continue;
        }
        std::string cell = num(c.worst) + " / " + num(c.p999);
        if (c.failures) cell += " (" + std::to_string(c.failures) + " failed)";
        if (li < judged && mt.target >= 0) cell += (c.failures == 0 && c.worst <= mt.target) ? " ✓" : " ✗";
        t += cell + " | ";
      }
      t += "\n";
    }
  }
  char head[512];
  std::snprintf(head, sizeof head,
                "rotkit accuracy report: %zu samples per family for rotkit, %zu for the C++ peers, %zu for the "
                "Python peers; cells are worst / 99.9th percentile; run time %.1f s\n\n",
                n, n_peer, python ? n_py : size_t(0), secs);
  std::string out = head + t;
  if (!py.note.empty()) out += "\nNote: " + py.note + "\n";
  out += all_met ? "\nrotkit meets every target.\n" : "\nrotkit MISSES targets:\n";
  for (const std::string& m : misses) out += "  " + m + "\n";
  if (show_worst) {
    out += "\nrotkit's worst samples (input as hex floats):\n";
    for (size_t fi = 0; fi < fs.size(); ++fi)
      for (size_t m = 0; m < fs[fi].metrics.size(); ++m) {
        if (worst_err[fi][m] < 0) continue;
        const size_t s = worst_at[fi][m];
        char b[64];
        std::snprintf(b, sizeof b, " = %.3g at sample %zu (%s):", worst_err[fi][m], s,
                      k_conventions[fs[fi].conv[s]].name);
        out += "  " + fs[fi].name + " / " + fs[fi].metrics[m].label + b;
        for (int i = 0; i < in_size(fs[fi].op); ++i) {
          std::snprintf(b, sizeof b, " %a", fs[fi].in[s][static_cast<size_t>(i)]);
          out += b;
        }
        out += "\n";
      }
  }
  std::fputs(out.c_str(), stdout);
  if (!markdown.empty()) {
    std::ofstream md(markdown);
    md << out;
  }
  return all_met ? 0 : 1;
}
