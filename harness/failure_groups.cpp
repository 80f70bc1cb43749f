#include "harness/failure_groups.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <utility>

namespace tb {

std::string reason_pattern(std::string_view message) {
  std::string out;
  const auto digit = [&](std::size_t i) { return std::isdigit(static_cast<unsigned char>(message[i])) != 0; };
  for (std::size_t i = 0; i < message.size();) {
    if (digit(i)) {
      while (i < message.size() && (digit(i) || (message[i] == '.' && i + 1 < message.size() && digit(i + 1)))) ++i;
      out += '#';
    } else {
      out += message[i++];
    }
  }
  return out;
}

std::vector<FailureGroup> failure_groups(const RunResult& run) {
  std::vector<std::pair<std::string, std::string>> order;  // (method, pattern) in first-seen order
  std::map<std::pair<std::string, std::string>, FailureGroup> groups;
  std::map<std::pair<std::string, std::string>, std::set<std::string>> messages;
  for (const auto& r : run.rows) {
    // A true leaf the segmentation never delivered is coverage (the
    // summaries' n_unmatched), not a failure of the method.
    if (r.ok || r.failure == Failure::NotFound) continue;
    // A crash, a timeout or a memory failure says so before its message.
    const std::string message =
        r.failure == Failure::Error ? r.error : std::string(failure_name(r.failure)) + ": " + r.error;
    const std::pair key{r.load_failed ? std::string() : r.method, reason_pattern(message)};
    auto [it, fresh] = groups.try_emplace(key);
    if (fresh) order.push_back(key);
    auto& g = it->second;
    messages[key].insert(message);
    if (std::find(g.samples.begin(), g.samples.end(), r.sample_id) == g.samples.end()) g.samples.push_back(r.sample_id);
    ++g.rows;
  }
  std::vector<FailureGroup> out;
  for (const auto& key : order) {
    FailureGroup g = std::move(groups[key]);
    g.method = key.first;
    const auto& m = messages[key];
    g.varies = m.size() > 1;
    g.reason = g.varies ? key.second : *m.begin();
    out.push_back(std::move(g));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const FailureGroup& a, const FailureGroup& b) { return a.samples.size() > b.samples.size(); });
  return out;
}

std::vector<std::string> methods_without_rows(const RunResult& run) {
  std::set<std::string> seen;
  for (const auto& r : run.rows) seen.insert(r.method);
  std::vector<std::string> out;
  for (const auto& m : run.methods)
    if (!seen.count(m)) out.push_back(m);
  return out;
}

}  // namespace tb
