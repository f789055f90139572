#include "datasets/core/process_memory.h"

#include <malloc.h>

namespace perceptbench {

void KeepLargeFrameBlocksMapped() {
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace perceptbench
