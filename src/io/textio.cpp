#include "textio.hpp"

#include <cctype>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <csignal>
#include <mutex>
#include <sstream>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

#include <nettle/sha2.h>

#include "error.hpp"

namespace fibnet {

namespace {
// spaces: every space, else only a leading or trailing one (which a reader trims).
std::string percent_encode(const std::string& s, bool spaces) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = s[i];
    if (c == '%' || c < ' ' || (c == ' ' && (spaces || i == 0 || i + 1 == s.size())) || c == 0x7f) {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}
}  // namespace

std::string encode_token(const std::string& s) { return percent_encode(s, true); }
std::string encode_value(const std::string& s) { return percent_encode(s, false); }

std::string decode_token(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

namespace {
// The live temporaries, for the signal handler: a fixed table of strdup'd paths, so that the
// handler only reads memory and calls unlink (both async-signal-safe).
constexpr int kMaxTemporaries = 16;
char* volatile g_temporaries[kMaxTemporaries];
std::mutex g_temporaries_mutex;

extern "C" void remove_temporaries_and_die(int sig) {
  for (int i = 0; i < kMaxTemporaries; ++i)
    if (char* p = g_temporaries[i]) ::unlink(p);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void register_temporary(const std::string& tmp) {
  static std::once_flag installed;
  std::call_once(installed, [] {
    // A signal that was ignored when the process started (SIGINT in a background job, SIGHUP
    // under nohup) stays ignored.
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGXFSZ})
      if (std::signal(sig, remove_temporaries_and_die) == SIG_IGN) std::signal(sig, SIG_IGN);
  });
  std::lock_guard<std::mutex> lock(g_temporaries_mutex);
  for (int i = 0; i < kMaxTemporaries; ++i)
    if (!g_temporaries[i]) {
      g_temporaries[i] = ::strdup(tmp.c_str());
      return;
    }
}

void unregister_temporary(const std::string& tmp) {
  std::lock_guard<std::mutex> lock(g_temporaries_mutex);
  for (int i = 0; i < kMaxTemporaries; ++i)
    if (char* p = g_temporaries[i]; p && tmp == p) {
      g_temporaries[i] = nullptr;
      std::free(p);
      return;
    }
}
}  // namespace

std::string AtomicFile::temporary(const std::string& path, int n) {
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(n);
}

std::string AtomicFile::target(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = path;
  for (int hops = 0; hops < 40 && fs::is_symlink(p, ec); ++hops) {  // (a dangling link too)
    const fs::path t = fs::read_symlink(p, ec);
    if (ec) break;
    p = t.is_absolute() ? t : p.parent_path() / t;
  }
  return p == fs::path(path) ? path : fs::weakly_canonical(p, ec).string();
}

namespace {
// A new temporary of path, open for writing: the first number whose name is free.
int create_temporary(const std::string& path, std::string& tmp) {
  for (int n = 0; n <= AtomicFile::kMaxTemporaryNumber; ++n) {
    tmp = AtomicFile::temporary(path, n);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(target(path)) {
  const int fd = create_temporary(path_, tmp_);
  if (fd < 0) throw InputError(path + ": cannot write: " + std::strerror(errno));
  register_temporary(tmp_);
  f_ = ::fdopen(fd, "w");
  if (!f_) {
    ::close(fd);
    ::unlink(tmp_.c_str());
    unregister_temporary(tmp_);
    throw InputError(path + ": cannot write: " + std::strerror(errno));
  }
}

void AtomicFile::probe(const std::string& path) {
  std::string tmp;
  const int fd = create_temporary(target(path), tmp);
  if (fd < 0) throw InputError(path + ": cannot write here: " + std::strerror(errno));
  ::close(fd);
  ::unlink(tmp.c_str());
}

DeferSignals::DeferSignals() {
  sigset_t s;
  sigemptyset(&s);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGXFSZ}) sigaddset(&s, sig);
  ::sigprocmask(SIG_BLOCK, &s, &old_);
}

DeferSignals::~DeferSignals() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }

AtomicFile::~AtomicFile() {
  if (f_) std::fclose(f_);
  if (!done_) std::remove(tmp_.c_str());
  unregister_temporary(tmp_);
}

void AtomicFile::printf(const char* format, ...) {
  va_list ap;
  va_start(ap, format);
  std::vfprintf(f_, format, ap);
  va_end(ap);
}

void AtomicFile::line(const std::string& s) {
  std::fputs(s.c_str(), f_);
  std::fputc('\n', f_);
}

void AtomicFile::commit() {
  bool bad = std::ferror(f_) != 0;
  bad |= std::fclose(f_) != 0;
  f_ = nullptr;
  if (bad) throw OutputError(path_ + ": write failed");
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw OutputError(path_ + ": cannot rename temporary file: " + std::strerror(errno));
  done_ = true;
}

void Header::write(AtomicFile& out) const {
  out.printf("# fibnet %s %d\n", kind.c_str(), version);
  out.printf("# tool = %s %s\n", tool.c_str(), FIBNET_VERSION);
  // A value is the rest of its line: encode_value keeps a newline in a path from starting a
  // new (forged) header line.
  for (const auto& [k, v] : items) out.printf("# %s = %s\n", k.c_str(), encode_value(v).c_str());
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  size_t i = 0, n = s.size();
  while (i < n) {
    while (i < n && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < n && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.emplace_back(s, i, j - i);
    i = j;
  }
  return out;
}

bool parse_header_item(const std::string& line, std::string& key, std::string& value) {
  // Exactly "# key = value": one '#' and one space, as the writer writes it ("## key = value"
  // and "#key = value" are comments, not items).
  if (line.size() < 3 || line[0] != '#' || line[1] != ' ' || line[2] == ' ' || line[2] == '#') return false;
  auto eq = line.find(" = ");
  if (eq == std::string::npos) return false;
  auto trim = [](const std::string& s, const char* leading) {
    size_t a = s.find_first_not_of(leading), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  key = trim(line.substr(2, eq - 2), " \t");
  value = decode_token(trim(line.substr(eq + 3), " \t"));  // (a value may start with '#')
  return !key.empty();
}

namespace {
std::mutex g_read_mutex;
std::map<std::string, std::string>& g_read_hashes() {
  static std::map<std::string, std::string> m;
  return m;
}
}  // namespace

std::string sha256_as_read(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_read_mutex);
  const auto it = g_read_hashes().find(path);
  return it == g_read_hashes().end() ? std::string() : it->second;
}

struct LineReader::Hash {
  sha256_ctx ctx;
  Hash() { sha256_init(&ctx); }
  void add(const char* p, size_t n) { sha256_update(&ctx, n, reinterpret_cast<const uint8_t*>(p)); }
  std::string hex() {
    uint8_t d[SHA256_DIGEST_SIZE];
    sha256_digest(&ctx, sizeof d, d);
    static const char* digits = "0123456789abcdef";
    std::string s;
    for (uint8_t b : d) s += digits[b >> 4], s += digits[b & 15];
    return s;
  }
};

LineReader::LineReader(const std::string& path, Limits limits) : path_(path), limits_(limits), hash_(new Hash) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw InputError(path + ": cannot open: " + std::strerror(errno));
}

LineReader::LineReader(const std::string& path, const std::string& text, Limits limits)
    : path_(path), limits_(limits), text_(&text), hash_(new Hash) {}

LineReader::~LineReader() {
  if (file_) std::fclose(file_);
}

// The next chunk of the file (or of the text: the same path through the reader).
bool LineReader::fill() {
  buf_.erase(0, at_);
  at_ = 0;
  char chunk[1 << 16];
  size_t n;
  if (file_) {
    n = std::fread(chunk, 1, sizeof chunk, file_);
    if (n == 0 && std::ferror(file_)) fail_at(line_no_, std::string("read error: ") + std::strerror(errno));
  } else {
    n = text_->copy(chunk, sizeof chunk, bytes_);
  }
  if (n == 0) return false;
  if ((bytes_ += n) > limits_.bytes)
    fail_at(line_no_ + 1, "the file is larger than " + std::to_string(limits_.bytes) + " bytes, the most a fibnet file may be");
  hash_->add(chunk, n);
  buf_.append(chunk, n);
  return true;
}

bool LineReader::read_line(std::string& s) {
  if (end_) return false;
  size_t searched = 0, lf;  // searched: bytes after at_ known to hold no LF
  while ((lf = buf_.find('\n', at_ + searched)) == std::string::npos) {
    searched = buf_.size() - at_;
    if (searched > limits_.line) break;
    if (!fill()) break;  // (fill() drops the bytes before at_: at_ becomes 0)
  }
  const size_t stop = lf == std::string::npos ? buf_.size() : lf;
  // (the line's length without its line end, LF or CRLF)
  const size_t length = stop - at_ - (stop > at_ && buf_[stop - 1] == '\r' && lf != std::string::npos);
  if (length > limits_.line) fail_at(line_no_ + 1, "a line longer than " + std::to_string(limits_.line) + " bytes");
  if (lf == std::string::npos && stop == at_) {  // the end
    end_ = true;
    if (file_) {  // (a text in memory is no file)
      std::lock_guard<std::mutex> lock(g_read_mutex);
      g_read_hashes().emplace(path_, hash_->hex());
    }
    return false;
  }
  s.assign(buf_, at_, stop - at_);
  at_ = lf == std::string::npos ? stop : lf + 1;
  return true;
}

std::string message_text(const std::string& s, size_t most) {
  std::string out;
  for (unsigned char ch : s) {
    if (out.size() >= most) return out + "...";
    if (ch < 0x20 || ch == 0x7f) out += strf("%%%02X", ch);  // a file's bytes quoted in a message: no raw control characters
    else out += static_cast<char>(ch);
  }
  return out;
}

bool LineReader::raw(std::string& line) {
  if (!read_line(line)) return false;
  ++line_no_;
  if (line_no_ == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte-order mark
  if (line.find('\0') != std::string::npos) fail("binary data (NUL byte)");
  const size_t end = line.find_last_not_of(" \t\r");  // CRLF line ends, trailing blanks
  line.erase(end == std::string::npos ? 0 : end + 1);
  // The header is the leading block of '#' lines: a "# key = value" comment further down (in a
  // data block, after the counts) is not metadata and overrides none.
  std::string k, v;
  if (in_header_ && parse_header_item(line, k, v)) {
    // A key names one value: given twice, which one the file means is not known.
    if (auto it = header_line_.find(k); it != header_line_.end())
      fail_at(line_no_, "'" + k + "' is given twice in the header (first at line " + std::to_string(it->second) + ")");
    header_[k] = v, header_line_[k] = line_no_;
  }
  else if (in_header_ && !line.empty() && line[0] != '#' && line.find_first_not_of(" \t") != std::string::npos) in_header_ = false;
  return true;
}

bool LineReader::next(std::vector<std::string>& tokens) {
  std::string s;
  while (raw(s)) {
    size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) continue;
    if (s[a] == '#') continue;
    tokens = split(s);
    return true;
  }
  return false;
}

void LineReader::fail(const std::string& what) const { fail_at(line_no_, what); }

int LineReader::header_line(const std::string& key) const {
  const auto it = header_line_.find(key);
  return it == header_line_.end() ? 0 : it->second;
}

void LineReader::fail_at(int line, const std::string& what) const {
  throw InputError(path_ + ":" + std::to_string(line) + ": " + message_text(what));
}

std::string parse_decimal(const std::string& token, double& x) {
  errno = 0;
  char* end = nullptr;
  x = std::strtod(token.c_str(), &end);
  // Decimal only: strtod would read "0x10" as 16.
  if (end == token.c_str() || *end != '\0' || token.find_first_of("xXpP") != std::string::npos) return "is not a number";
  if (!std::isfinite(x)) return "is not finite";
  // A value that underflows (1e-400 to 0 or a subnormal) is not the value written.
  if (errno == ERANGE) return "is beyond what a double holds";
  return "";
}

double LineReader::to_double(const std::string& token, const char* what) const {
  double x;
  if (const std::string why = parse_decimal(token, x); !why.empty()) fail(std::string(what) + " " + why + ": '" + token + "'");
  return x;
}

long LineReader::to_long(const std::string& token, const char* what) const {
  errno = 0;
  char* end = nullptr;
  long x = std::strtol(token.c_str(), &end, 10);
  if (end == token.c_str() || *end != '\0' || errno == ERANGE)
    fail(std::string(what) + " is not an integer: '" + token + "'");
  return x;
}

}  // namespace fibnet
