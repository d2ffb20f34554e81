// rotkit command-line tool — the one writer of output files (output_file.hpp).
#include "output_file.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <random>

#include "common.hpp"

namespace rotkit::cli {

const char* const output_file_help =
    R"(Output files (-o): a regular file (or a new name) is written to a temporary file
  .rotkit-XXXXXX in its directory and renamed at the end: a failed or interrupted run
  (SIGINT, SIGTERM, SIGHUP, ...: the temporary file is removed, exit status 128 + signal)
  leaves an existing file as it was and creates none; a replaced file keeps its permission
  bits (and owner, where allowed). A symbolic link is followed and the file it leads to is
  replaced (the link is kept). A device, FIFO, /dev/stdout or /dev/fd/N is written straight
  through, as standard output is.)";

namespace {

// ---- removing temporary files on signals -----------------------------------------------------
//
// The handler may only do what is async-signal-safe: it unlinks the registered names (kept in
// static buffers, never allocated) and re-raises the signal with its default action, so the
// process ends as it would have without the temporary file (status 128 + signal).

constexpr int slot_count = 8;
constexpr std::size_t slot_bytes = 4096;  // PATH_MAX: a longer name cannot be opened anyway
char temp_paths[slot_count][slot_bytes];
std::atomic<bool> temp_used[slot_count];
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler reads these flags");

constexpr int caught_signals[] = {SIGHUP, SIGINT,  SIGQUIT, SIGPIPE, SIGALRM,   SIGTERM,
                                  SIGUSR1, SIGUSR2, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF};
constexpr int caught_count = sizeof caught_signals / sizeof caught_signals[0];
struct sigaction previous[caught_count];
bool taken[caught_count];
int active_slots = 0;
std::mutex registry_mutex;

void remove_temporaries_and_reraise(int sig) {
  for (int i = 0; i < slot_count; ++i)
    if (temp_used[i].load()) ::unlink(temp_paths[i]);
  ::signal(sig, SIG_DFL);
  ::raise(sig);  // delivered when the handler returns (the signal is blocked while it runs)
}

sigset_t caught_set() {
  sigset_t s;
  sigemptyset(&s);
  for (const int sig : caught_signals) sigaddset(&s, sig);
  return s;
}

// Takes over the signals whose action is the default one (an ignored signal stays ignored; a
// handler someone else installed stays theirs). Called with registry_mutex held.
void install_handlers() {
  struct sigaction ours {};
  ours.sa_handler = remove_temporaries_and_reraise;
  ours.sa_mask = caught_set();
  ours.sa_flags = SA_RESTART;
  for (int i = 0; i < caught_count; ++i) {
    taken[i] = false;
    if (::sigaction(caught_signals[i], nullptr, &previous[i]) != 0) continue;
    if ((previous[i].sa_flags & SA_SIGINFO) != 0 || previous[i].sa_handler != SIG_DFL) continue;
    taken[i] = ::sigaction(caught_signals[i], &ours, nullptr) == 0;
  }
}

void restore_handlers() {
  for (int i = 0; i < caught_count; ++i)
    if (taken[i]) ::sigaction(caught_signals[i], &previous[i], nullptr);
}

// Registers `path` for removal on a signal; -1 if every slot is in use or the name is too long
// for one (then the file is not removed on a signal, still on every other way out).
int register_temporary(const std::string& path) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  if (path.size() >= slot_bytes) return -1;
  for (int i = 0; i < slot_count; ++i) {
    if (temp_used[i].load()) continue;
    std::memcpy(temp_paths[i], path.c_str(), path.size() + 1);
    if (active_slots++ == 0) install_handlers();
    temp_used[i].store(true);  // after the name is complete: the handler never sees half a name
    return i;
  }
  return -1;
}

void release_temporary(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(registry_mutex);
  temp_used[slot].store(false);
  if (--active_slots == 0) restore_handlers();
}

// Creates a new file `dir`/`prefix`XXXXXX`suffix` (O_EXCL, mode 0666 less the umask, as any new
// file) and registers it; returns the descriptor, or -1 with errno set. The caught signals are
// blocked in this thread from the file's creation to its registration, so a signal cannot come
// between them.
int create_temporary(const std::string& dir, const std::string& prefix, const std::string& suffix, std::string& path,
                     int& slot) {
  static const char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  static std::mt19937_64 rng(std::random_device{}() ^ static_cast<std::uint64_t>(::getpid()) ^
                             static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
  const std::string base = dir.empty() ? std::string(".") : dir;
  const std::string lead = base + (base.back() == '/' ? "" : "/") + prefix;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    std::string name = lead;
    for (int k = 0; k < 6; ++k) name += alphabet[rng() % (sizeof alphabet - 1)];
    name += suffix;
    const sigset_t block = caught_set();
    sigset_t old;
    ::pthread_sigmask(SIG_BLOCK, &block, &old);
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOCTTY, 0666);
    const int e = errno;
    if (fd >= 0) slot = register_temporary(name);
    ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
    if (fd >= 0) {
      path = std::move(name);
      return fd;
    }
    if (e != EEXIST) {
      errno = e;
      return -1;
    }
  }
  errno = EEXIST;
  return -1;
}

// ---- what the destination is -----------------------------------------------------------------

bool starts_with(const std::string& s, std::string_view prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// The descriptor that /dev/stdout, /dev/stderr, /dev/fd/N or /proc/self/fd/N (also
// /proc/thread-self/fd/N and /proc/<this pid>/fd/N) stand for, as the shell reads them: the
// process's own descriptor (its offset and flags, e.g. O_APPEND of `>>`, are shared), or -1.
int own_descriptor(const std::string& p) {
  if (p == "/dev/stdout") return STDOUT_FILENO;
  if (p == "/dev/stderr") return STDERR_FILENO;
  const std::string prefixes[] = {"/dev/fd/", "/proc/self/fd/", "/proc/thread-self/fd/",
                                  "/proc/" + std::to_string(::getpid()) + "/fd/"};
  for (const std::string& prefix : prefixes) {
    if (!starts_with(p, prefix)) continue;
    const std::string rest = p.substr(prefix.size());
    if (rest.empty() || rest.size() > 9 || rest.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::atoi(rest.c_str());
  }
  return -1;
}

struct Destination {
  OutputFile::Mode mode = OutputFile::Mode::replace;
  std::string target;    // the file written (links followed)
  bool exists = false;   // replace: an existing regular file (st is its status)
  struct stat st {};
  int own_fd = -1;       // through: the process's descriptor to write to, or -1 (open target)
  bool append = false;   // through: open with O_APPEND (/proc links to regular files)
};

Destination resolve(const std::string& path, const std::string& option) {
  Destination d;
  std::string p = path;
  for (int hop = 0; hop < 40; ++hop) {
    d.target = p;
    if ((d.own_fd = own_descriptor(p)) >= 0) {
      d.mode = OutputFile::Mode::through;
      return d;
    }
    if (starts_with(p, "/proc/") || starts_with(p, "/dev/fd/")) {
      // A /proc link leads to an open file, not to a name: written through, never replaced.
      struct stat st {};
      if (::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        throw usage_error(option + ": '" + path + "' is a directory; give a file name");
      d.mode = OutputFile::Mode::through;
      d.append = true;
      return d;
    }
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return d;  // a new name (or the missing target of a dangling link)
      throw cli_error(exit_io, option + ": cannot write '" + path + "': " + std::strerror(errno));
    }
    if (S_ISLNK(st.st_mode)) {
      std::string link(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 1, '\0');
      ssize_t n = 0;
      while ((n = ::readlink(p.c_str(), link.data(), link.size())) >= static_cast<ssize_t>(link.size()))
        link.resize(link.size() * 2);
      if (n < 0) throw cli_error(exit_io, option + ": cannot follow the link '" + p + "': " + std::strerror(errno));
      link.resize(static_cast<std::size_t>(n));
      p = !link.empty() && link[0] == '/' ? link : directory_of(p) + "/" + link;
      continue;
    }
    if (S_ISDIR(st.st_mode)) throw usage_error(option + ": '" + path + "' is a directory; give a file name");
    if (S_ISREG(st.st_mode)) {
      d.exists = true;
      d.st = st;
      return d;
    }
    d.mode = OutputFile::Mode::through;  // a character or block device, a FIFO, a socket
    return d;
  }
  throw cli_error(exit_io, option + ": cannot write '" + path + "': " + std::strerror(ELOOP));
}

}  // namespace

// ---- OutputFile ------------------------------------------------------------------------------

void OutputFile::refuse_directory(const std::string& path, const std::string& option, const std::string& advice) {
  struct stat st {};
  if (!path.empty() && path != "-" && ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw usage_error(option + ": '" + path + "' is a directory; " + advice);
}

OutputFile::OutputFile(const std::string& path, std::ostream& stdout_stream, std::string option)
    : stream_(stdout_stream), path_(path), option_(std::move(option)), target_(path) {
  if (path_ == "-") return;
  const Destination d = resolve(path_, option_);
  mode_ = d.mode;
  target_ = d.target;
  if (mode_ == Mode::through) {
    if (d.own_fd >= 0) {
      fd_ = ::fcntl(d.own_fd, F_DUPFD_CLOEXEC, 3);
    } else {
      fd_ = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | (d.append ? O_APPEND : 0));
    }
    if (fd_ < 0) fail("cannot write", errno);
    return;
  }
  const std::string dir = directory_of(target_);
  fd_ = create_temporary(dir, ".rotkit-", "", temp_, slot_);
  if (fd_ < 0) {
    const int e = errno;
    if (d.exists && (e == EACCES || e == EPERM || e == EROFS))
      throw cli_error(exit_io, option_ + ": cannot write '" + path_ + "': " + std::strerror(e) + " (it is replaced " +
                                   "through a temporary file in '" + dir + "', which must be writable)");
    fail("cannot write", e);
  }
  if (d.exists) {
    // Keep the replaced file's owner and group where the process may set them (root; a group
    // the user belongs to), then its permission bits, less set-user/group-ID if the owner
    // could not be kept (as cp does).
    mode_t bits = d.st.st_mode & 07777;
    if (d.st.st_uid != ::geteuid() || d.st.st_gid != ::getegid()) {
      if (::fchown(fd_, d.st.st_uid, d.st.st_gid) != 0) {
        if (::fchown(fd_, static_cast<uid_t>(-1), d.st.st_gid) != 0 || d.st.st_uid != ::geteuid())
          bits &= ~static_cast<mode_t>(S_ISUID | S_ISGID);
      }
    }
    if (::fchmod(fd_, bits) != 0) {
      const int e = errno;
      // A constructor that throws runs no destructor: the temporary file goes here.
      ::close(fd_);
      fd_ = -1;
      ::unlink(temp_.c_str());
      release_temporary(slot_);
      slot_ = -1;
      fail("cannot keep the permission bits of", e);
    }
  }
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) {
    // Through: what was written so far goes out, as it would on standard output.
    if (mode_ == Mode::through && !buffer_.empty()) {
      std::size_t done = 0;
      while (done < buffer_.size()) {
        const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += static_cast<std::size_t>(n);
      }
    }
    ::close(fd_);
  }
  if (!temp_.empty() && !committed_) ::unlink(temp_.c_str());
  release_temporary(slot_);
}

void OutputFile::fail(const std::string& what, int error) const {
  throw cli_error(exit_io, option_ + ": " + what + " '" + path_ + "': " + std::strerror(error));
}

void OutputFile::write_all(const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd_, p, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      throw cli_error(exit_io, "writing '" + path_ + "' failed: " + std::strerror(e));
    }
    p += k;
    n -= static_cast<std::size_t>(k);
  }
}

void OutputFile::flush_buffer() {
  const std::string pending = std::move(buffer_);
  buffer_.clear();
  write_all(pending.data(), pending.size());
}

void OutputFile::write(std::string_view bytes) {
  if (bytes.empty()) return;
  if (mode_ == Mode::stream) {
    stream_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!stream_) throw cli_error(exit_io, "writing the output failed");
    return;
  }
  constexpr std::size_t buffer_bytes = std::size_t(1) << 16;
  if (buffer_.size() + bytes.size() < buffer_bytes) {
    buffer_.append(bytes.data(), bytes.size());
    return;
  }
  flush_buffer();
  if (bytes.size() >= buffer_bytes) {
    write_all(bytes.data(), bytes.size());
  } else {
    buffer_.assign(bytes.data(), bytes.size());
  }
}

void OutputFile::commit() {
  if (mode_ == Mode::stream) {
    stream_.flush();
    if (!stream_) throw cli_error(exit_io, "writing the output failed");
    committed_ = true;
    return;
  }
  flush_buffer();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int e = errno;
    throw cli_error(exit_io, "writing '" + path_ + "' failed: " + std::strerror(e));
  }
  if (mode_ == Mode::replace) {
    if (::rename(temp_.c_str(), target_.c_str()) != 0) {
      const int e = errno;
      throw cli_error(exit_io, option_ + ": cannot write '" + path_ + "': renaming the temporary file '" + temp_ +
                                   "' onto it failed: " + std::strerror(e));
    }
  }
  committed_ = true;
}

// ---- ScratchFile -----------------------------------------------------------------------------

ScratchFile::ScratchFile(const std::string& suffix) {
  const char* env = std::getenv("TMPDIR");
  const std::string dir = env && *env ? env : "/tmp";
  const int fd = create_temporary(dir, "rotkit-", suffix, path_, slot_);
  if (fd < 0)
    throw cli_error(exit_io, "cannot create a scratch file in '" + dir + "' (TMPDIR) for the PNG converter: " +
                                 std::strerror(errno));
  ::close(fd);
}

ScratchFile::~ScratchFile() {
  ::unlink(path_.c_str());
  release_temporary(slot_);
}

void ScratchFile::write(std::string_view bytes) {
  const int fd = ::open(path_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  bool ok = fd >= 0;
  int e = errno;
  for (std::size_t done = 0; ok && done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      e = errno;
      ok = false;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (fd >= 0 && ::close(fd) != 0 && ok) {
    e = errno;
    ok = false;
  }
  if (!ok) throw cli_error(exit_io, "writing the scratch file '" + path_ + "' failed: " + std::strerror(e));
}

std::string ScratchFile::read() const {
  const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw cli_error(exit_io, "reading the scratch file '" + path_ + "' failed: " + std::strerror(errno));
  std::string out;
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw cli_error(exit_io, "reading the scratch file '" + path_ + "' failed: " + std::strerror(e));
    }
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return out;
}

}  // namespace rotkit::cli
