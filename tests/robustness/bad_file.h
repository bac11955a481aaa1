// Broken copies of a good input file for the bad-input suite: each case is the bytes of
// one broken file and a fragment its error must contain, so a test can check that the reader
// refuses it and says what is wrong, not only that it fails.
#ifndef INGRESS_TESTS_ROBUSTNESS_BAD_FILE_H_
#define INGRESS_TESTS_ROBUSTNESS_BAD_FILE_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace ingress::testing {

struct BadFile {
  std::string name;   // what is broken, also the file's stem
  std::string bytes;  // the file
  std::string says;   // a fragment the error must contain (compared without case)
  // The library reader cannot know it is wrong (a vehicle name the catalog, read later, lacks):
  // only the command that reads the file with its context must refuse it.
  bool only_the_command_knows = false;
};

// `text` with its first `from` replaced by `to`; a test fails when `from` is not there, so a
// change of the good file cannot silently turn a broken case into the good one.
inline std::string Replaced(const std::string& text, const std::string& from,
                            const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the good file";
  if (at == std::string::npos) return text;
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// The breakages every format shares: nothing, a cut at `cut_after` (a fragment of the good file
// after which the rest is lost), bytes that are not UTF-8, and binary noise with NUL bytes.
inline std::vector<BadFile> CommonBreakages(const std::string& good, const std::string& cut_after,
                                            const std::string& empty_says,
                                            const std::string& cut_says,
                                            const std::string& bytes_says) {
  const auto cut = good.find(cut_after);
  EXPECT_NE(cut, std::string::npos) << "'" << cut_after << "' is not in the good file";
  std::string noise;
  for (int i = 0; i < 512; ++i) noise.push_back(static_cast<char>((i * 37 + 11) % 256));
  return {
      {"empty", "", empty_says},
      {"truncated", good.substr(0, cut + cut_after.size()), cut_says},
      {"not_utf8", "\xff\xfe\x80\x81" + good, bytes_says},
      {"binary_noise", noise, bytes_says},
  };
}

inline bool ContainsIgnoringCase(std::string text, std::string fragment) {
  auto lower = [](std::string& s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  };
  lower(text);
  lower(fragment);
  return text.find(fragment) != std::string::npos;
}

// What a crashed, aborted or sanitizer-stopped program leaves on stderr.
inline bool LooksLikeACrash(const std::string& err) {
  for (const char* sign : {"terminate called", "Sanitizer", "runtime error:", "Segmentation",
                           "Aborted", "core dumped", "what():"}) {
    if (err.find(sign) != std::string::npos) return true;
  }
  return false;
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_ROBUSTNESS_BAD_FILE_H_
