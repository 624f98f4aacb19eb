// Run a function on a thread with a large stack. assimp's importers recurse
// once per level of a file's node hierarchy, so a file nested 20,000 levels
// deep overflows an ordinary 8 MiB stack and kills the process; 512 MiB of
// address space (committed only as it is used) takes it in stride.
#pragma once

#include <cstddef>
#include <functional>

namespace fcg::mesh {

constexpr std::size_t kImportStackBytes = std::size_t{512} << 20;

// Runs fn on a new thread with `stack_bytes` of stack and waits for it; an
// exception thrown by fn is rethrown here. Falls back to calling fn directly
// when no such thread can be made. Either way fn runs in the "C" locale
// (uselocale), so what it parses does not depend on the host's setlocale().
void run_with_large_stack(const std::function<void()> &fn, std::size_t stack_bytes = kImportStackBytes);

}  // namespace fcg::mesh
