#include "plugin.hpp"

#include <dlfcn.h>
#include <unistd.h>

namespace fibnet {

void* plugin_entry(const std::string& library, const char* symbol, std::string* why) {
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  std::string dir = n > 0 ? std::string(exe, static_cast<size_t>(n)) : std::string();
  dir = dir.substr(0, dir.find_last_of('/') + 1);
  void* h = ::dlopen((dir + library).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    *why = "cannot load " + library + ": " + ::dlerror();
    return nullptr;
  }
  void* entry = ::dlsym(h, symbol);
  if (!entry) *why = library + " has no entry point " + symbol + ": " + ::dlerror();
  return entry;
}

}  // namespace fibnet
