// PCL's console verbosity, set in one place (core/pcl_console.hpp).
#include "core/pcl_console.hpp"

#include <pcl/console/print.h>

#include <atomic>
#include <mutex>

namespace tb {
namespace {

std::atomic<bool> g_verbose{false};
std::once_flag g_applied;

void apply(bool verbose) {
  pcl::console::setVerbosityLevel(verbose ? pcl::console::L_WARN : pcl::console::L_ALWAYS);
}

}  // namespace

void set_pcl_console_verbose(bool verbose) {
  // The once_flag is spent here too, so that a later use_pcl_console()
  // never puts the default back over an explicit choice.
  std::call_once(g_applied, [] {});
  g_verbose.store(verbose);
  apply(verbose);
}

bool pcl_console_verbose() { return g_verbose.load(); }

void use_pcl_console() {
  std::call_once(g_applied, [] { apply(g_verbose.load()); });
}

}  // namespace tb
