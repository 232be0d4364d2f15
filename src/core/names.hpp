// An enumeration's names, one table per enumeration: the one place where a value is spelled, so
// that the option that reads it, the file that records it and the message that lists the
// accepted values cannot disagree.
#pragma once
#include <array>
#include <string>
#include <utility>

namespace fibnet {

template <class E, size_t N>
struct Names {
  std::array<std::pair<E, const char*>, N> items;

  const char* operator()(E e) const {
    for (const auto& [v, n] : items)
      if (v == e) return n;
    return "?";
  }
  // The value named s, into e; false if s names none.
  bool parse(const std::string& s, E& e) const {
    for (const auto& [v, n] : items)
      if (s == n) {
        e = v;
        return true;
      }
    return false;
  }
  // "a, b or c": the accepted names, for a refusal.
  std::string choices() const {
    std::string s;
    for (size_t i = 0; i < N; ++i) s += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(items[i].second);
    return s;
  }
};

template <class E, class... T>
constexpr auto names(std::pair<E, const char*> first, T... rest) {
  return Names<E, 1 + sizeof...(T)>{{{first, rest...}}};
}

}  // namespace fibnet
