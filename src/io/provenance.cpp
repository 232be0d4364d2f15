#include "provenance.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nettle/sha2.h>
#include <nettle/version.h>
#include <unistd.h>

#include "error.hpp"
#include "textio.hpp"

namespace fibnet {

std::string build_description() {
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return "unknown (no build record beside the tool)";
  std::string dir(exe, static_cast<size_t>(n));
  dir = dir.substr(0, dir.find_last_of('/') + 1);
  std::ifstream in(dir + "fibnet-build.txt");
  std::string line;
  if (!in || !std::getline(in, line) || line.empty()) return "unknown (no build record beside the tool)";
  return line;
}

std::string nettle_version() { return "nettle " + std::to_string(NETTLE_VERSION_MAJOR) + "." + std::to_string(NETTLE_VERSION_MINOR); }

namespace {
std::string hex(const uint8_t* d, size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (size_t i = 0; i < n; ++i) s += digits[d[i] >> 4], s += digits[d[i] & 15];
  return s;
}
}  // namespace

std::string sha256_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot open: " + std::strerror(errno));
  sha256_ctx ctx;
  sha256_init(&ctx);
  uint8_t buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) sha256_update(&ctx, n, buf);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw InputError(path + ": read error");
  uint8_t d[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, sizeof d, d);
  return hex(d, sizeof d);
}

std::string sha256_input(const std::string& path) {
  const std::string read = sha256_as_read(path);
  return read.empty() ? sha256_file(path) : read;
}

std::string sha256_files(const std::vector<std::string>& paths) {
  std::string lines;
  for (const auto& p : paths) lines += sha256_input(p) + "  " + p + "\n";
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, lines.size(), reinterpret_cast<const uint8_t*>(lines.data()));
  uint8_t d[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, sizeof d, d);
  return hex(d, sizeof d);
}

}  // namespace fibnet
