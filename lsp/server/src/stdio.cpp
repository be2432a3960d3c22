// The stdio transport: a reader thread turns stdin into message bodies; the main thread handles
// them in order and, whenever no message is waiting, publishes the diagnostics that are due: the
// changes that arrived while the last analysis ran are all applied before the next one.
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <iostream>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "lightshop/lsp/json_rpc.h"
#include "lightshop/lsp/server.h"

namespace lightshop::lsp {

int run_stdio(ServerOptions options) {
  std::ios::sync_with_stdio(false);
  // std::cin flushes std::cout before every read; from the reader thread that flush would race
  // with the writer (and send messages twice). The writer flushes each message itself.
  std::cin.tie(nullptr);
  MessageWriter writer(std::cout);
  Server server([&](const nlohmann::json& m) { writer.write(m); }, options);

  std::mutex mutex;
  std::condition_variable ready;
  std::deque<ReadResult> queue;
  // Ids of requests the client cancelled before the server came to them (LSP's $/cancelRequest).
  std::set<std::string> cancelled;
  bool ended = false;
  bool stop_reading = false;

  std::thread reader([&] {
    MessageReader in(std::cin);
    for (;;) {
      ReadResult r = in.read();
      std::lock_guard<std::mutex> lock(mutex);
      if (r.status == ReadStatus::EndOfStream || stop_reading) {
        ended = true;
        ready.notify_one();
        return;
      }
      if (r.status == ReadStatus::Message && r.body.find("$/cancelRequest") != std::string::npos) {
        nlohmann::json cancel = parse_message(r.body);
        if (cancel.is_object() && cancel.value("method", "") == "$/cancelRequest" &&
            cancel.contains("params") && cancel["params"].is_object() && cancel["params"].contains("id"))
        {
          // Cancels of requests already answered are never erased: keep the set bounded.
          if (cancelled.size() > 1024) cancelled.clear();
          cancelled.insert(cancel["params"]["id"].dump());
        }
      }
      queue.push_back(std::move(r));
      ready.notify_one();
    }
  });

  int code = 1;  // the input ended without `exit`: the client is gone
  for (;;) {
    std::optional<ReadResult> message;
    {
      std::unique_lock<std::mutex> lock(mutex);
      auto has_work = [&] { return !queue.empty() || ended; };
      // Messages first: a burst of changes is applied as a whole, then analysed once.
      std::optional<Clock::time_point> due;
      if (queue.empty()) {
        lock.unlock();
        due = server.flush(Clock::now());
        lock.lock();
      }
      if (queue.empty()) {
        if (due) {
          ready.wait_until(lock, *due, has_work);
        } else {
          ready.wait(lock, has_work);
        }
      }
      if (!queue.empty()) {
        message = std::move(queue.front());
        queue.pop_front();
      } else if (ended) {
        break;
      }
    }
    if (!message) continue;
    if (message->status == ReadStatus::Malformed) {
      server.malformed(message->error);
    } else {
      nlohmann::json parsed = parse_message(message->body);
      bool was_cancelled = false;
      if (parsed.is_object() && parsed.contains("id") && parsed.contains("method")) {
        std::lock_guard<std::mutex> lock(mutex);
        was_cancelled = cancelled.erase(parsed["id"].dump()) > 0;
      }
      if (was_cancelled) {
        writer.write(make_error(parsed["id"], error_code::kRequestCancelled, "the request was cancelled"));
      } else if (parsed.is_discarded()) {
        server.handle_raw(message->body);
      } else {
        server.handle(parsed);
      }
    }
    if (server.exit_requested()) {
      code = server.exit_code();
      break;
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    stop_reading = true;
  }
  // The reader may be blocked in a read that never returns; it is not joined.
  reader.detach();
  std::cout.flush();
  return code;
}

}  // namespace lightshop::lsp
