#pragma once
// Checks on error messages: the value must appear by itself, as a whole token, not only inside
// the file name, the key or the allowed text (where a short value like "0" or "gain" would be
// found by a plain substring search even when the message never names it).
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

namespace ismc::test {

// `value` occurs in `msg` as a whole token (not as part of a longer number or word).
inline bool contains_token(const std::string& msg, const std::string& value) {
  auto part = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_';
  };
  for (std::size_t pos = msg.find(value); pos != std::string::npos;
       pos = msg.find(value, pos + 1)) {
    const bool before_ok = pos == 0 || (!part(msg[pos - 1]) && msg[pos - 1] != '-');
    const std::size_t end = pos + value.size();
    const bool after_ok = end >= msg.size() || !part(msg[end]);
    if (before_ok && after_ok) return true;
  }
  return false;
}

inline std::string without(std::string s, const std::string& what) {
  if (what.empty()) return s;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what))
    s.erase(p, what.size());
  return s;
}

// The message names the file and the key, contains every allowed text, and names one of
// `values` as a token outside the file name, the key and the allowed texts.
inline void expect_names_file_key_value_allowed(const std::string& msg, const std::string& file,
                                                const std::string& key,
                                                const std::vector<std::string>& values,
                                                const std::vector<std::string>& allowed) {
  EXPECT_NE(msg.find(file), std::string::npos) << "message does not name the file " << file << ":\n"
                                               << msg;
  EXPECT_NE(msg.find(key), std::string::npos) << "message does not name the key " << key << ":\n"
                                              << msg;
  std::string rest = without(without(msg, file), key);
  for (const auto& a : allowed) rest = without(rest, a);
  bool has_value = false;
  for (const auto& v : values) has_value = has_value || contains_token(rest, v);
  EXPECT_TRUE(has_value) << "message does not name the value (" << values.front() << "):\n" << msg;
  for (const auto& a : allowed)
    EXPECT_NE(msg.find(a), std::string::npos) << "message lacks '" << a << "' (what is allowed):\n"
                                              << msg;
}

}  // namespace ismc::test
