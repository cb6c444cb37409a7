#pragma once

#include <cstdio>
#include <string>

namespace motion::test {

/// How many frames of the capture `pcap` match the display filter `filter`, as tshark reads
/// them; −1 when tshark could not be run.
inline long tshark_count(const std::string& pcap, const std::string& filter) {
  const std::string cmd = "tshark -r " + pcap + " -Y '" + filter + "' 2>/dev/null | wc -l";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  long n = -1;
  if (p != nullptr && std::fscanf(p, "%ld", &n) != 1) n = -1;
  if (p != nullptr) ::pclose(p);
  return n;
}

}  // namespace motion::test
