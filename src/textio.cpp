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
#include <unistd.h>

#include "error.hpp"

namespace fibnet {

std::string fmt(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string shortest(double x) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

namespace {
std::string percent_encode(const std::string& s, bool spaces) {
  std::string out;
  for (unsigned char c : s) {
    if (c == '%' || c < ' ' || (spaces && c == ' ') || c == 0x7f) {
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
    for (int sig : {SIGINT, SIGTERM, SIGHUP})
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

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // The temporary lives beside the target (same file system, so rename is atomic) and carries
  // the pid, so that concurrent make -j jobs never share one.
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  register_temporary(tmp_);
  f_ = std::fopen(tmp_.c_str(), "w");
  if (!f_) {
    unregister_temporary(tmp_);
    throw InputError(path_ + ": cannot write: " + std::strerror(errno));
  }
}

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
  if (bad) throw InputError(path_ + ": write failed");
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw InputError(path_ + ": cannot rename temporary file: " + std::strerror(errno));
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
  if (line.empty() || line[0] != '#') return false;
  auto eq = line.find(" = ");
  if (eq == std::string::npos) return false;
  auto trim = [](std::string s) {
    size_t a = s.find_first_not_of(" \t#"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  key = trim(line.substr(0, eq));
  value = decode_token(trim(line.substr(eq + 3)));
  return !key.empty();
}

LineReader::LineReader(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open: " + std::strerror(errno));
  std::string s;
  while (std::getline(in, s)) add(std::move(s));
  if (in.bad()) throw InputError(path + ": read error");
}

void LineReader::add(std::string s) {
  if (lines_.empty() && s.rfind("\xEF\xBB\xBF", 0) == 0) s.erase(0, 3);  // UTF-8 byte-order mark
  if (!s.empty() && s.back() == '\r') s.pop_back();                      // CRLF line end
  if (s.find('\0') != std::string::npos)
    throw InputError(path_ + ":" + std::to_string(lines_.size() + 1) + ": binary data (NUL byte)");
  lines_.push_back(std::move(s));
}

LineReader::LineReader(const std::string& path, const std::string& text) : path_(path) {
  size_t a = 0;
  while (a < text.size()) {
    size_t b = text.find('\n', a);
    if (b == std::string::npos) b = text.size();
    add(text.substr(a, b - a));
    a = b + 1;
  }
}

bool LineReader::raw(std::string& line) {
  if (pos_ >= lines_.size()) return false;
  line = lines_[pos_++];
  line_no_ = static_cast<int>(pos_);
  std::string k, v;
  if (parse_header_item(line, k, v)) header_[k] = v;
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

void LineReader::fail_at(int line, const std::string& what) const {
  throw InputError(path_ + ":" + std::to_string(line) + ": " + what);
}

double LineReader::to_double(const std::string& token, const char* what) const {
  errno = 0;
  char* end = nullptr;
  double x = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0')
    fail(std::string(what) + " is not a number: '" + token + "'");
  if (!std::isfinite(x)) fail(std::string(what) + " is not finite: '" + token + "'");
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
