#pragma once
// Clean stop on SIGINT / SIGTERM: the handler only sets a flag (async-signal-safe);
// every wait loop in vpf waits in slices of kStopPollInterval and checks it, so a
// process finishes its current step, flushes and deletes its DDS entities.

#include <chrono>

namespace vpf {

constexpr std::chrono::milliseconds kStopPollInterval{50};

void install_stop_signals();  // SIGINT, SIGTERM -> request_stop()
void request_stop();
bool stop_requested();
void clear_stop_request();  // for tests that stop and restart loops in one process

}  // namespace vpf
