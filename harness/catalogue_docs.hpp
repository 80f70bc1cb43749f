// What `traitbench list methods|stages --options` prints and docs/catalogue.md
// holds, generated from the catalogues and their options tables (the one
// place each option is declared): every method and stage with its citation,
// summary and options (key, type, default, valid range, unit, meaning,
// source).
#pragma once

#include <string>

namespace tb {

// One line per method: id<TAB>level<TAB>traits<TAB>citation (the contract),
// with --options one indented line per option after it:
// "  key<TAB>type<TAB>default<TAB>range<TAB>unit<TAB>meaning<TAB>source".
[[nodiscard]] std::string methods_listing(bool with_options);
// id<TAB>citation<TAB>summary, options as above.
[[nodiscard]] std::string stages_listing(bool with_options);

// docs/catalogue.md: every method and stage, with a table of its options.
[[nodiscard]] std::string catalogue_markdown();

}  // namespace tb
