// rotkit command-line tool — the one writer of output files (`batch -o`, `draw -o`, `plot -o`,
// the PNG beside an SVG). Every subcommand that writes a file goes through OutputFile, so the
// rule below holds for all of them (GNU install and rsync are the anchors for the details):
//
//  - "-" is the subcommand's standard-output stream.
//  - A regular file, or a name that does not exist yet, is replaced atomically: the bytes go to
//    a temporary file ".rotkit-XXXXXX" in the destination's directory (short, so that every
//    name the file system accepts works), renamed onto the destination by commit(). A failed
//    run leaves an existing destination as it was and creates none. An existing destination
//    keeps its permission bits, and its owner and group where the process may set them.
//  - A symbolic link is followed (chains too, relative targets from the link's directory); the
//    file it leads to is replaced as above and the link is kept. A dangling link creates its
//    target.
//  - Anything else (a character device such as /dev/null, a FIFO, a socket's or terminal's
//    /dev/stdout, /dev/fd/N, /proc/self/fd/N and other /proc links) is written straight through,
//    with no temporary file and no rename: such a destination gets the bytes as they are written,
//    as standard output would (a failed run may have written part of the output).
//  - While a temporary file exists, SIGHUP, SIGINT, SIGQUIT, SIGPIPE, SIGALRM, SIGTERM, SIGUSR1,
//    SIGUSR2, SIGXCPU, SIGXFSZ, SIGVTALRM and SIGPROF remove it and then end the process by the
//    same signal (the shell's status 128 + signal number). A signal the process ignores (nohup)
//    or handles itself is left alone; SIGKILL cannot be caught.
#pragma once

#include <ostream>
#include <string>
#include <string_view>

namespace rotkit::cli {

/// The rule above in a few lines, for the --help texts of the subcommands that write files.
extern const char* const output_file_help;

/// One output file being written, by the rule in the file comment. Destroyed without commit(),
/// it removes its temporary file (an existing destination is left as it was).
class OutputFile {
 public:
  /// How the destination is written.
  enum class Mode {
    stream,   ///< "-": the standard-output stream given to the constructor
    replace,  ///< a regular file or a new name: temporary file in its directory, then rename()
    through,  ///< a device, FIFO, /dev/stdout-like link: written straight through
  };

  /// Opens `path` for writing (a FIFO: blocks until it has a reader, as the shell's `>` does).
  /// `option` names the flag in messages ("-o").
  /// @throws cli_error exit_usage (2) if `path` is a directory (links followed);
  ///   exit_io (4) if the destination or its temporary file cannot be created or opened.
  OutputFile(const std::string& path, std::ostream& stdout_stream, std::string option = "-o");
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  /// Appends bytes (buffered). @throws cli_error exit_io (4) if writing fails (disk full, ...).
  void write(std::string_view bytes);
  /// Writes what is buffered and completes the file: closes it and, in replace mode, renames
  /// the temporary file onto the destination. @throws cli_error exit_io (4) on failure (the
  ///   temporary file is removed, an existing destination is left as it was).
  void commit();

  Mode mode() const { return mode_; }
  /// The file that gets the bytes: the destination after following links ("-" for stream).
  const std::string& target() const { return target_; }

  /// A usage error (exit 2) if `path` is a directory (links followed); nothing else is checked
  /// or created. For subcommands that check their command line before doing any work.
  static void refuse_directory(const std::string& path, const std::string& option = "-o",
                               const std::string& advice = "give a file name");

 private:
  void flush_buffer();
  void write_all(const char* p, std::size_t n);
  [[noreturn]] void fail(const std::string& what, int error) const;

  std::ostream& stream_;
  std::string path_, option_, target_, temp_;
  Mode mode_ = Mode::stream;
  int fd_ = -1;
  int slot_ = -1;  // the signal-cleanup slot of temp_
  bool committed_ = false;
  std::string buffer_;
};

/// A scratch file for a helper program (the PNG converter): created empty in $TMPDIR (or /tmp),
/// removed by the destructor and, like OutputFile's temporary files, on the signals above.
class ScratchFile {
 public:
  /// A new empty file named "rotkit-XXXXXX" + `suffix`. @throws cli_error exit_io (4).
  explicit ScratchFile(const std::string& suffix);
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile();
  const std::string& path() const { return path_; }
  /// Replaces the contents by `bytes`. @throws cli_error exit_io (4).
  void write(std::string_view bytes);
  /// The whole contents. @throws cli_error exit_io (4).
  std::string read() const;

 private:
  std::string path_;
  int slot_ = -1;
};

}  // namespace rotkit::cli
