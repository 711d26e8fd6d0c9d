// dermis-bench sweep: error against the CPU reference and GPU time per pass over kernel x taps x
// light-texture size x subdivision level, on the embedded default head, the Lee Perry-Smith head, or any
// glTF.
#pragma once

namespace dermis::bench {

// argv after "sweep". Returns the process exit code.
int runSweep(int argc, char** argv);

}  // namespace dermis::bench
