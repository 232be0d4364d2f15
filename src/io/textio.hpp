// Plain-text files: the conventions every fibnet format shares (README, "File formats").
//  - A file starts with '#' header lines. "# key = value" lines are metadata; the first line
//    names the format ("# fibnet <kind> <version>").
//  - Doubles are written with %.17g so that they read back to the same bits.
//  - Outputs are written to a temporary name beside the target and renamed when complete, so
//    that a failed run never leaves a half-written file under the real name.
#pragma once
#include <csignal>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "format.hpp"

namespace fibnet {

// Values that are one whitespace-separated token in a file (a solution's network path, a
// summary's run name): '%', whitespace and control characters are written %XX (two hex
// digits), so that a path with a space or a newline stays one token and cannot inject a line.
// Header values (the rest of a '# key = value' line) keep their spaces: encode_value writes
// only '%', control characters (a newline would start a forged header line) and a leading or
// trailing space (which the reader trims) as %XX. decode_token undoes either. A text value that
// travels from a header into a file's data (a network's seed into a solution) is encode_token'd
// there: one token, whatever the header held.

std::string encode_token(const std::string& s);
std::string encode_value(const std::string& s);
std::string decode_token(const std::string& s);

// An output file that appears under its name only when commit() succeeds. Its temporary is
// removed when the object dies, and also on SIGINT, SIGTERM, SIGHUP or SIGXFSZ (a file size
// limit, ulimit -f, reached while writing): a handler installed with the first AtomicFile
// unlinks every live temporary, then lets the signal kill the process.
// The output is the file the path names: where its last component is a symbolic link, the
// link's target (the link stays a link). The temporary is created new (O_EXCL, O_NOFOLLOW): a
// file or a link planted under its name is never written through.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  // The temporary of an output path: beside it (rename is atomic within a file system), with
  // the pid, so that concurrent make -j jobs never share one, and a number n, the first that
  // names no file yet. kMaxTemporaryNumber bounds n (and so the name's length).
  static constexpr int kMaxTemporaryNumber = 99;
  static std::string temporary(const std::string& path, int n = kMaxTemporaryNumber);
  // The file a path names: the target of a symbolic link (followed to its end), else the path.
  static std::string target(const std::string& path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() { return f_; }
  void printf(const char* format, ...) __attribute__((format(printf, 2, 3)));
  void line(const std::string& s);
  void commit();  // flush, close, rename; throws InputError if the disk refused
  // Creates and removes the temporary of path: whether an output there can be written at all,
  // asked before any work (throws InputError with the reason).
  static void probe(const std::string& path);

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  bool done_ = false;
};

// While it lives, SIGINT, SIGTERM, SIGHUP and SIGXFSZ wait: a run's outputs are committed one
// after another, and a signal between two commits would leave some of them without the rest.
class DeferSignals {
 public:
  DeferSignals();
  ~DeferSignals();  // the signals that came meanwhile are delivered now
  DeferSignals(const DeferSignals&) = delete;
  DeferSignals& operator=(const DeferSignals&) = delete;

 private:
  sigset_t old_;
};

// The header every output starts with: format line, producing tool and version, parameters.
struct Header {
  std::string kind;     // "network", "points", "solution", ...
  std::string tool;     // "fn-solve"
  int version = 1;      // of the format (tables: 2)
  std::vector<std::pair<std::string, std::string>> items;  // parameters and metadata, in order
  void add(const std::string& key, const std::string& value) { items.emplace_back(key, value); }
  void add(const std::string& key, double value) { items.emplace_back(key, shortest(value)); }
  void write(AtomicFile& out) const;
};

// Line-by-line reader that knows where it is, for error messages "file:line: what". Lines may
// end in LF or CRLF (the CR is dropped), a UTF-8 byte-order mark before the first line is
// skipped, and trailing blanks (spaces, tabs) are dropped from every line: files edited on
// Windows or by hand read as the same file, and a marker ("# end") matches exactly.
// The file is read as the parser asks for lines, in one pass, with limits: a line longer than
// Limits::line or a file larger than Limits::bytes is refused ("file:line: ..."), so that what
// it holds in memory is what the parser keeps (bounded by the counts the file declares), not
// what a source offers (an endless FIFO). The bytes read are hashed as they are read: a file
// read to its end records its SHA-256 (sha256_as_read), the record of the input being the
// bytes that were parsed, whatever the file is or becomes (a pipe, a file replaced later).
struct ReadLimits {
  // A --list of 1e5 paths on one line is ~6 MB; 4 GiB holds the raw network of a 1e6-fibre
  // RVE (make bench-million: ~1.1 GB before the prestretch clips it to the cube), the largest
  // the project solves.
  size_t line = size_t(16) << 20;
  size_t bytes = size_t(4) << 30;
};
class LineReader {
 public:
  using Limits = ReadLimits;
  explicit LineReader(const std::string& path, Limits limits = {});  // throws InputError if unreadable
  // The same over text in memory, named path in messages (for tests and the fuzzer).
  LineReader(const std::string& path, const std::string& text, Limits limits = {});
  LineReader(const std::string& path, std::string&& text, Limits limits = {}) = delete;  // (read where it lies)
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // Next line that is neither blank nor a comment, split on whitespace; false at end of file.
  bool next(std::vector<std::string>& tokens);
  // Next line, whatever it is (for strict structural lines); false at end of file.
  // Both collect in header() the "# key = value" lines of the file's header, the leading block
  // of '#' lines (not those further down: a comment in a data block is no metadata).
  bool raw(std::string& line);

  // (a key given twice in the header is refused, at its second line)
  const std::map<std::string, std::string>& header() const { return header_; }
  int header_line(const std::string& key) const;  // the line of a header key; 0 if it has none
  int line_number() const { return line_no_; }
  const std::string& path() const { return path_; }
  const Limits& limits() const { return limits_; }
  [[noreturn]] void fail(const std::string& what) const;   // at the current line
  [[noreturn]] void fail_at(int line, const std::string& what) const;

  double to_double(const std::string& token, const char* what) const;  // finite only
  long to_long(const std::string& token, const char* what) const;

 private:
  bool read_line(std::string& s);  // the next line as read, without its LF; false at the end
  bool fill();                     // more bytes into buf_; false at the end of the source
  std::string path_;
  Limits limits_;
  std::FILE* file_ = nullptr;      // the source: a file, or
  const std::string* text_ = nullptr;  // a text in memory (the caller's, alive while read)
  std::string buf_;                // what has been read and not yet consumed
  size_t at_ = 0;                  // in buf_
  size_t bytes_ = 0;               // read from the source so far
  bool end_ = false;
  int line_no_ = 0;
  std::map<std::string, std::string> header_;
  std::map<std::string, int> header_line_;
  bool in_header_ = true;  // still in the leading block of '#' lines
  struct Hash;
  std::unique_ptr<Hash> hash_;
};

// The SHA-256 (hex) of the bytes a LineReader read of this path, in the pass that parsed them,
// if it read the file to its end; "" otherwise. By the path as given.
std::string sha256_as_read(const std::string& path);

// A decimal number (no hexadecimal, finite, not underflowing): "" if token is one, into x; else
// why not ("is not a number", "is not finite", "is beyond what a double holds").
std::string parse_decimal(const std::string& token, double& x);

// Text for a one-line message: control characters written %XX, cut to `most` bytes (a file's
// bytes quoted in an error: a CR-only file is one "line", an escape sequence would act).
std::string message_text(const std::string& s, size_t most = 300);

// "key = value" from a line "# key = value" (exactly one '#' and one space before the key), or false.
bool parse_header_item(const std::string& line, std::string& key, std::string& value);
std::vector<std::string> split(const std::string& s);

}  // namespace fibnet
