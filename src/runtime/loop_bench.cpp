#include "telenano/runtime/loop_bench.hpp"

#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::runtime {

LoopBenchResult run_loop_bench(const LoopBenchParams& p) {
  StackConfig c;
  c.surface = "synthetic:tips";
  // Approach, stay in contact, retract: the tick's cost with and without contact.
  approach_retract_for(c, p.seconds);
  c.session.rate_hz = p.rate_hz;
  c.session.spin_margin = p.sleep_only ? 0.0 : p.spin_margin;
  c.session.cpu = p.cpu;
  c.session.realtime = p.realtime;
  c.session.lock_memory = p.realtime;
  TeleopStack stack(c);
  Session& s = stack.session();
  s.start();
  s.wait();
  const LoopStats& st = s.stats();
  LoopBenchResult r;
  for (std::size_t i = 0; i < kLoopComponents; ++i) r.components[i] = st.histograms[i].summary();
  r.missed = st.missed.load();
  r.ticks = st.ticks.load();
  r.realtime = s.realtime_granted();
  r.cpu = s.pinned_cpu();
  r.spin_margin = s.spin_margin();
  return r;
}

}  // namespace telenano::runtime
