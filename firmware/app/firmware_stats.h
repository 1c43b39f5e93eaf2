// The firmware's statistics at exit (stdout and --stats-json): timing, inputs, trips, arming,
// signed commands and the step decisions kept. One writer for every tool that reads them
// (tools/sil, the soak and timing reports). Numbers have 10 significant digits.
#pragma once

#include <ostream>

#include "app/firmware_loop.h"
#include "platform/stack_watermark.h"

namespace biped {

void writeFirmwareStats(std::ostream& out, const FirmwareLoop& loop, const LoopConfig& cfg, const char* realtime,
                        const StackWatermark& stack);

}  // namespace biped
