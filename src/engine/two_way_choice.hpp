#pragma once
// One of two ways of doing a thing, chosen from what each cost lately. Each way's cost is a
// running mean over the times it was taken in a row (a try after times of the other starts
// afresh: things have moved on since). The next time takes the cheaper, way 1 while either is
// unmeasured and when they tie, and every `try_every` times the other once, so that a change is
// seen. RebuildTuner (seconds a candidate) and SweepOrder (pair visits a step) are two.
namespace shearbox {

class TwoWayChoice {
 public:
  TwoWayChoice(int try_every, double weight) : try_every_(try_every), weight_(weight) {}

  // Whether the next time should take way 1.
  bool second() const { return state_.second; }
  // The last time took way 1 (second) or way 0, at `cost` (> 0; anything else teaches nothing).
  void took(bool second, double cost) {
    if (!(cost > 0.0)) return;
    State& s = state_;
    double& mean = s.cost[second];
    mean = mean > 0.0 && second == s.last ? mean + weight_ * (cost - mean) : cost;
    s.last = second;
    const bool both = s.cost[0] > 0.0 && s.cost[1] > 0.0;
    const bool cheaper = !both || s.cost[1] <= s.cost[0];  // way 1, until both are measured
    if (!both || ++s.since_tried >= try_every_) {  // the other way, never or not lately measured
      s.second = !second;
      s.since_tried = 0;
    } else {
      s.second = cheaper;
    }
  }

  // Restart support.
  struct State {
    double cost[2] = {0.0, 0.0};  // way 0, way 1 (0: not measured yet)
    int since_tried = 0;          // times since the way not taken was tried
    bool last = true;             // the way of the last time measured
    bool second = true;
  };
  const State& state() const { return state_; }
  void restore(const State& s) { state_ = s; }

 private:
  int try_every_;
  double weight_;  // of the latest time in the running mean
  State state_;
};

}  // namespace shearbox
