// Plain-text files: the conventions every fibnet format shares (README, "File formats").
//  - A file starts with '#' header lines. "# key = value" lines are metadata; the first line
//    names the format ("# fibnet <kind> <version>").
//  - Doubles are written with %.17g so that they read back to the same bits.
//  - Outputs are written to a temporary name beside the target and renamed when complete, so
//    that a failed run never leaves a half-written file under the real name.
#pragma once
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace fibnet {

// %.17g: the shortest printf format that round-trips every double (the data columns).
std::string fmt(double x);
// The shortest decimal that reads back to the same double (std::to_chars): header values,
// where people read them (param.B = 3.8, not 3.7999999999999998).
std::string shortest(double x);

// Values that are one whitespace-separated token in a file (a solution's network path, a
// summary's run name): '%', whitespace and control characters are written %XX (two hex
// digits), so that a path with a space or a newline stays one token and cannot inject a line.
// Header values (the rest of a '# key = value' line) keep their spaces: encode_value writes
// only '%' and control characters (a newline would start a forged header line) as %XX.
// decode_token undoes either.
std::string encode_token(const std::string& s);
std::string encode_value(const std::string& s);
std::string decode_token(const std::string& s);

// An output file that appears under its name only when commit() succeeds. Its temporary is
// removed when the object dies, and also on SIGINT, SIGTERM or SIGHUP (a handler installed
// with the first AtomicFile unlinks every live temporary, then lets the signal kill the process).
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() { return f_; }
  void printf(const char* format, ...) __attribute__((format(printf, 2, 3)));
  void line(const std::string& s);
  void commit();  // flush, close, rename; throws InputError if the disk refused

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  bool done_ = false;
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
// end in LF or CRLF (the CR is dropped), and a UTF-8 byte-order mark before the first line is
// skipped: files edited on Windows read as the same file.
class LineReader {
 public:
  explicit LineReader(const std::string& path);  // throws InputError if unreadable
  // The same over text in memory, named path in messages (for tests and the fuzzer).
  LineReader(const std::string& path, const std::string& text);

  // Next line that is neither blank nor a comment, split on whitespace; false at end of file.
  bool next(std::vector<std::string>& tokens);
  // Next line, whatever it is (for strict structural lines); false at end of file.
  // Both collect the "# key = value" lines they pass in header().
  bool raw(std::string& line);

  const std::map<std::string, std::string>& header() const { return header_; }
  int line_number() const { return line_no_; }
  size_t remaining() const { return lines_.size() - pos_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;   // at the current line
  [[noreturn]] void fail_at(int line, const std::string& what) const;

  double to_double(const std::string& token, const char* what) const;  // finite only
  long to_long(const std::string& token, const char* what) const;

 private:
  void add(std::string line);  // one line as read: BOM, CR and NUL handled here
  std::string path_;
  std::vector<std::string> lines_;
  size_t pos_ = 0;
  int line_no_ = 0;
  std::map<std::string, std::string> header_;
};

// "key = value" from a '#' comment line, or false.
bool parse_header_item(const std::string& line, std::string& key, std::string& value);
std::vector<std::string> split(const std::string& s);

}  // namespace fibnet
