//! The runner is a core with observers: a user's own observer beside the built-in ones sees
//! every frame, in order, with the forces the run's metrics are made of; stepping the core by
//! hand gives the same frames as `run`.
//!
//! Tolerance: none — the same scenario stepped the same way gives the same bits.

use arm_sim::scenario::load_scenario;
use arm_sim::sim::{run, Frame, Measurements, Observer, RunOptions, Runner, SimError, Variant};

/// Counts frames, checks their order and keeps the peak force.
#[derive(Default)]
struct Peak {
    frames: u64,
    last_step: u64,
    peak_n: f64,
}

impl Observer for Peak {
    fn observe(&mut self, frame: &Frame<'_>) -> Result<(), SimError> {
        assert_eq!(frame.step, self.last_step + 1, "frames in step order");
        self.last_step = frame.step;
        self.frames += 1;
        self.peak_n = frame.forces_n.iter().copied().fold(self.peak_n, f64::max);
        Ok(())
    }
}

fn short_strike() -> arm_sim::scenario::LoadedScenario {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/strike_rubber.toml"
    );
    let mut sc = load_scenario(path.as_ref()).expect("shipped scenario");
    sc.scenario.world.duration_s = 1.0;
    sc
}

#[test]
fn an_own_observer_sees_every_frame_of_the_run() {
    let sc = short_strike();
    let result = run(&sc, &RunOptions::default()).expect("run");

    let mut runner = Runner::new(&sc, Variant::Sea, None).expect("runner");
    let mut metrics = Measurements::new(runner.world(), runner.dt_s(), runner.steps());
    let mut peak = Peak::default();
    runner
        .run_with(&mut [&mut metrics, &mut peak])
        .expect("stepping");
    assert_eq!(peak.frames, result.steps);
    assert_eq!(runner.steps(), result.steps);
    let (contacts, _) = metrics.results(runner.world(), false);
    assert!(peak.peak_n > 0.0, "the strike touches the pad");
    assert_eq!(peak.peak_n, result.contacts[0].metrics.peak_force_n);
    assert_eq!(contacts, result.contacts);
}

#[test]
fn advancing_by_hand_stops_at_the_duration() {
    let sc = short_strike();
    let mut runner = Runner::new(&sc, Variant::Sea, None).expect("runner");
    let mut n = 0;
    while let Some(frame) = runner.advance().expect("step") {
        n += 1;
        assert!(!frame.diverged);
    }
    assert_eq!(n, runner.steps());
    assert!(runner.advance().expect("done").is_none());
}
