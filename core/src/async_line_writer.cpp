#include "async_line_writer.hpp"

#include "softafford/config_error.hpp"

namespace softafford::core {

AsyncLineWriter::AsyncLineWriter(const std::string& path) : file_(path) {
  if (!file_) throw RuntimeFault("cannot open " + path + " for writing");
  thread_ = std::thread([this] { run(); });
}

AsyncLineWriter::~AsyncLineWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
  file_.flush();
}

void AsyncLineWriter::push(std::string line) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(line));
  }
  wake_.notify_one();
}

void AsyncLineWriter::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  drained_.wait(lock, [this] { return queue_.empty() && !writing_; });
}

void AsyncLineWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty() && stopping_) break;
    std::deque<std::string> batch;
    batch.swap(queue_);
    writing_ = true;
    lock.unlock();
    for (const auto& line : batch) file_ << line << '\n';
    file_.flush();
    lock.lock();
    writing_ = false;
    drained_.notify_all();
  }
}

}  // namespace softafford::core
