#pragma once

namespace motiondex {

// Everything main() does after creating the QApplication: options
// (--library FILE, --screenshots DIR, --benchmark [--json FILE]), the window.
int runApplication(int argc, char **argv);

} // namespace motiondex
