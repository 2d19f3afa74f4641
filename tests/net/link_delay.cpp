#include "link_delay.hpp"

#include <arpa/inet.h>
#include <linux/netfilter.h>
#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <random>

#include <libnetfilter_queue/libnetfilter_queue.h>

namespace telenano::net::test {

using Clock = std::chrono::steady_clock;

struct LinkDelayQueue {
  LinkDelay* owner = nullptr;
  nfq_handle* h = nullptr;
  nfq_q_handle* qh = nullptr;
  int fd = -1;
  struct Held {
    std::uint32_t id;
    Clock::time_point due;
  };
  std::deque<Held> held;  // arrival order; a constant delay keeps it ordered by `due`
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u{0.0, 1.0};

  // Each queued packet: dropped now, or held until its due time.
  static int on_packet(nfq_q_handle* qh, nfgenmsg*, nfq_data* nfa, void* data) {
    auto* q = static_cast<LinkDelayQueue*>(data);
    const nfqnl_msg_packet_hdr* ph = nfq_get_msg_packet_hdr(nfa);
    if (ph == nullptr) return 0;
    const std::uint32_t id = ntohl(ph->packet_id);
    if (q->u(q->rng) < q->owner->loss_) {
      nfq_set_verdict(qh, id, NF_DROP, 0, nullptr);
      q->owner->dropped_.fetch_add(1, std::memory_order_relaxed);
    } else {
      q->held.push_back({id, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(q->owner->delay_))});
    }
    return 0;
  }

  void release_due() {
    const Clock::time_point now = Clock::now();
    while (!held.empty() && held.front().due <= now) {
      nfq_set_verdict(qh, held.front().id, NF_ACCEPT, 0, nullptr);
      held.pop_front();
      owner->passed_.fetch_add(1, std::memory_order_relaxed);
    }
  }
};

LinkDelay::LinkDelay(double delay_s, double loss, std::uint16_t queue, std::uint64_t seed)
    : delay_(delay_s), loss_(loss), queue_(queue), seed_(seed) {}

LinkDelay::~LinkDelay() { stop(); }

bool LinkDelay::start(std::string& why) {
  auto* q = new LinkDelayQueue;
  q->owner = this;
  q->rng.seed(seed_);
  q->h = nfq_open();
  if (q->h == nullptr) {
    why = std::string("nfq_open: ") + std::strerror(errno);
    delete q;
    return false;
  }
  q->qh = nfq_create_queue(q->h, queue_, &LinkDelayQueue::on_packet, q);
  if (q->qh == nullptr) {
    why = std::string("nfq_create_queue: ") + std::strerror(errno);
    nfq_close(q->h);
    delete q;
    return false;
  }
  // Metadata only (the verdict needs the id, not the payload); room for the
  // ~80 packets a 1 kHz exchange has in flight over 20 ms each way, and more.
  nfq_set_mode(q->qh, NFQNL_COPY_META, 0);
  nfq_set_queue_maxlen(q->qh, 8192);
  nfnl_rcvbufsiz(nfq_nfnlh(q->h), 8u << 20);
  q->fd = nfq_fd(q->h);
  q_ = q;
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
  return true;
}

void LinkDelay::stop() {
  if (thread_.joinable()) {
    stop_.store(true);
    thread_.join();
  }
  if (q_ != nullptr) {
    for (const auto& p : q_->held) nfq_set_verdict(q_->qh, p.id, NF_ACCEPT, 0, nullptr);
    nfq_destroy_queue(q_->qh);
    nfq_close(q_->h);
    delete q_;
    q_ = nullptr;
  }
}

void LinkDelay::run() {
  alignas(8) char buf[4096];
  while (!stop_.load(std::memory_order_relaxed)) {
    // Wake for the next due packet (to the microsecond), or every 5 ms to see stop().
    long long wait_ns = 5'000'000;
    if (!q_->held.empty())
      wait_ns = std::clamp<long long>(
          std::chrono::duration_cast<std::chrono::nanoseconds>(q_->held.front().due - Clock::now()).count(), 0,
          wait_ns);
    const timespec ts{static_cast<time_t>(wait_ns / 1'000'000'000), static_cast<long>(wait_ns % 1'000'000'000)};
    pollfd pfd{q_->fd, POLLIN, 0};
    if (ppoll(&pfd, 1, &ts, nullptr) > 0 && (pfd.revents & POLLIN) != 0) {
      // Everything already queued, then the verdicts that are due.
      for (;;) {
        const ssize_t n = recv(q_->fd, buf, sizeof buf, MSG_DONTWAIT);
        if (n <= 0) break;
        nfq_handle_packet(q_->h, buf, static_cast<int>(n));
      }
    }
    q_->release_due();
  }
}

}  // namespace telenano::net::test
