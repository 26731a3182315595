#pragma once
// The git commit the running binary was built from (cmake/build_commit.cmake): a 12-digit hash,
// with "+dirty" when the checkout had uncommitted changes, or "unknown" outside a git checkout.
// summary.json records it, so a result kept for years still names the code that made it.

namespace creepdem {

const char* build_commit();

}  // namespace creepdem
