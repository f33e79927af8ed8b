// SOFT9_CAPTURE_DIR: when this environment variable names a directory, every
// frame presented in the process is written there as frame_NNNNNN.png
// (000000, 000001, ... in presentation order, one counter per process).
#pragma once

#include "wsi/frame_buffer.h"

namespace soft9 {

// Writes `frame` (its mutex held by the caller) when capture is enabled.
// Capture failures are ignored: presentation never fails because a file
// could not be written.
void CaptureFrameIfEnabled(const FrameBuffer& frame);

}  // namespace soft9
