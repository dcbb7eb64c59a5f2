// Writes lines to a file from a background thread, so the control loop never waits on I/O.
#pragma once

#include <condition_variable>
#include <deque>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>

namespace softafford::core {

class AsyncLineWriter {
 public:
  /// Opens `path` for writing (truncates). Throws RuntimeFault if it cannot.
  explicit AsyncLineWriter(const std::string& path);
  /// Flushes every queued line, then closes.
  ~AsyncLineWriter();
  AsyncLineWriter(const AsyncLineWriter&) = delete;
  AsyncLineWriter& operator=(const AsyncLineWriter&) = delete;

  /// Queues one line (a newline is appended). Takes a mutex briefly; never waits on I/O.
  void push(std::string line);
  /// Blocks until everything queued so far is on disk.
  void flush();

 private:
  void run();
  std::ofstream file_;
  std::mutex mutex_;
  std::condition_variable wake_, drained_;
  std::deque<std::string> queue_;
  bool stopping_ = false;
  bool writing_ = false;
  std::thread thread_;
};

}  // namespace softafford::core
