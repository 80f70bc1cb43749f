// `traitbench audit [DIR] [--json] [--strict]`: the papers' printed figures
// recomputed from their rows (harness/audit.hpp).
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "harness/audit.hpp"
#include "harness/commands/commands.hpp"

namespace tb {

int audit_command(const AuditArgs& a) {
  const std::filesystem::path dir = a.dir.empty() ? default_paper_tables() : std::filesystem::path(a.dir);
  if (!std::filesystem::is_directory(dir))
    fail_input(fmt::format("audit: {}: not a folder of paper tables (give DIR or set TRAITBENCH_PAPER_TABLES)",
                           dir.string()));
  const auto rows = audit_paper_tables(dir, parse_seed(a.seed, "--seed"));
  if (a.json) fmt::print("{}\n", audit_json(rows).dump(2, ' ', false, nlohmann::json::error_handler_t::replace));
  else fmt::print("{}", audit_text(rows));
  // A contradiction in a paper is a finding, not a failure of the command;
  // --strict turns it into an exit status for scripts.
  return a.strict && audit_failures(rows) > 0 ? 1 : 0;
}

}  // namespace tb
