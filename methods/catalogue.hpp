// One catalogue class for methods and for stages: entries by id, refusing
// duplicates and incomplete entries, answering an unknown id with the known
// ones, and selecting by comma-separated shell globs ("lw.*,angle.pca_normal").
// The entries are listed once, explicitly (methods/catalogue.cpp,
// methods/stage/catalogue.cpp): no self-registration through global
// constructors, which linkers drop from static libraries.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace tb {

// Shell-style glob match with '*' and '?'.
[[nodiscard]] bool glob_match(const std::string& pattern, const std::string& text) noexcept;

// Splits "a,b,,c" into its non-empty parts.
[[nodiscard]] std::vector<std::string> split_globs(const std::string& globs);

// "a, b, c", or "none".
[[nodiscard]] std::string join_ids(const std::vector<std::string>& ids);

// T has a string `id`; check_entry(const T&) (found by argument-dependent
// lookup) throws tb::Error (Usage) when an entry is incomplete.
template <class T>
class Catalogue {
 public:
  explicit Catalogue(std::string noun) : noun_(std::move(noun)) {}

  // Throws tb::Error (Usage) on a duplicate id or an incomplete entry.
  void add(T entry) {
    if (entry.id.empty()) fail_usage(noun_ + " catalogue: an entry has an empty id");
    check_entry(entry);
    if (entries_.count(entry.id)) fail_usage(noun_ + " catalogue: duplicate " + noun_ + " id " + entry.id);
    auto id = entry.id;
    entries_.emplace(std::move(id), std::move(entry));
  }

  [[nodiscard]] const T* find(const std::string& id) const noexcept {
    auto it = entries_.find(id);
    return it == entries_.end() ? nullptr : &it->second;
  }

  // Throws tb::Error (Usage) listing the known ids when `id` is unknown.
  [[nodiscard]] const T& get(const std::string& id) const {
    if (const T* e = find(id)) return *e;
    fail_usage("unknown " + noun_ + " '" + id + "' (known: " + join_ids(ids()) + ")");
  }

  // Entries whose id matches any of the comma-separated globs, in id order;
  // throws (Usage) when a glob matches nothing, listing the known ids.
  [[nodiscard]] std::vector<const T*> match(const std::string& globs) const {
    const auto patterns = split_globs(globs);
    if (patterns.empty()) fail_usage("no " + noun_ + " pattern given (known: " + join_ids(ids()) + ")");
    for (const auto& p : patterns) {
      bool any = false;
      for (const auto& [id, e] : entries_) any = any || glob_match(p, id);
      if (!any)
        fail_usage(noun_ + " pattern '" + p + "' matches no " + noun_ + " (known: " + join_ids(ids()) + ")");
    }
    std::vector<const T*> out;
    for (const auto& [id, e] : entries_)
      for (const auto& p : patterns)
        if (glob_match(p, id)) {
          out.push_back(&e);
          break;
        }
    return out;
  }

  // Every entry, in id order.
  [[nodiscard]] std::vector<const T*> all() const {
    std::vector<const T*> out;
    for (const auto& [id, e] : entries_) out.push_back(&e);
    return out;
  }

  [[nodiscard]] std::vector<std::string> ids() const {
    std::vector<std::string> out;
    for (const auto& [id, e] : entries_) out.push_back(id);
    return out;
  }

  [[nodiscard]] const std::string& noun() const noexcept { return noun_; }

 private:
  std::string noun_;
  std::map<std::string, T> entries_;
};

}  // namespace tb
