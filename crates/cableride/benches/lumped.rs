//! Reference-cable benchmarks: the issue-6 target (137 m span, 200 segments, the robot
//! crossing the whole span at 0.43 m/s in ≤ 2 s on one core), plus the statics behind it.

use cableride::cable::lumped::{LoadMotion, LumpedCable, SimulationSettings};
use cableride::cable::{CableProperties, ElasticCatenary};
use cableride::reference;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

/// Thesis Table 1 steel rod (r = 0.025 m, E = 180 GPa, 7847 kg/m³), the case of the tests.
fn thesis_rod() -> CableProperties {
    cableride::cable::conductor::thesis_rod_properties(reference::ROUNDED_STEEL_MASS_DENSITY)
}

/// ASTER570 all-aluminium-alloy conductor (μ = 1.571 kg/m, EA = 3.65e7 N; physics.md §5).
fn aster570() -> CableProperties {
    CableProperties {
        mass_per_length: 1.571,
        axial_stiffness: 3.65e7,
        gravity: 9.81,
    }
}

fn crossing(c: &mut Criterion, name: &str, props: CableProperties) {
    let elastic = ElasticCatenary::from_span_sag(&props, 137.0, 2.5).unwrap();
    let cable = LumpedCable::from_elastic(&elastic, 200, 0.0, 0.0).unwrap();
    let motion = LoadMotion::ConstantSpeed {
        start: 0.0,
        speed: 0.43,
        distance: elastic.unstretched_length(),
    };
    let settings = SimulationSettings::default();
    let mut group = c.benchmark_group("lumped");
    group.sample_size(10);
    group.bench_function(
        format!("crossing 137 m, 200 segments, 0.43 m/s, 90 kg, max_step 0.02 s ({name})"),
        |b| {
            b.iter(|| {
                cable
                    .simulate_moving_mass(black_box(90.0), &motion, &settings)
                    .unwrap()
            });
        },
    );
    group.finish();
}

fn lumped(c: &mut Criterion) {
    crossing(c, "thesis rod", thesis_rod());
    crossing(c, "ASTER570", aster570());
    let elastic = ElasticCatenary::from_span_sag(&thesis_rod(), 137.0, 2.5).unwrap();
    let cable = LumpedCable::from_elastic(&elastic, 200, 0.0, 0.0).unwrap();
    c.bench_function("lumped/static_state 200 segments (thesis rod)", |b| {
        b.iter(|| cable.static_state(None).unwrap());
    });
    let state = cable.static_state(None).unwrap();
    c.bench_function("lumped/natural_modes 3+3, 200 segments (thesis rod)", |b| {
        b.iter(|| cable.natural_modes(&state, None, 3).unwrap());
    });
    c.bench_function(
        "elastic/from_span_sag + point load at x/L = 0.3 (thesis rod)",
        |b| {
            b.iter(|| {
                let e = ElasticCatenary::from_span_sag(&thesis_rod(), 137.0, 2.5).unwrap();
                e.point_load_deflection(black_box(0.3 * 137.0), 90.0 * 9.81)
                    .unwrap()
            });
        },
    );
}

/// Issue 17: the robot (Table 7, 35 kg) standing on ASTER570 — its exact-kink static state and
/// loaded modes, and the coupled in-plane rocking modes at one position (the map of 100
/// positions costs 100 of these).
fn standing_robot(c: &mut Criterion) {
    use cableride::cable::lumped::{RockingBody, StationaryMass};
    let elastic = ElasticCatenary::from_span_sag(&aster570(), 137.0, 2.5).unwrap();
    let robot = cableride::robot::RobotParameters::table7();
    let body = RockingBody {
        mass: robot.m_t + robot.m_act,
        moment: robot.restoring_moment(robot.l_act),
        inertia: robot.inertia(robot.l_act),
    };
    let s = elastic.unstretched_length() / 3.0;
    let load = StationaryMass {
        mass: body.mass,
        material_position: s,
    };
    let mut group = c.benchmark_group("standing robot (ASTER570, s = L0/3)");
    group.sample_size(10);
    for n in [100usize, 200] {
        let cable = LumpedCable::from_elastic(&elastic, n, 0.0, 0.0).unwrap();
        group.bench_function(
            format!("static_state + natural_modes 3+3, {n} segments"),
            |b| {
                b.iter(|| {
                    let st = cable.static_state(Some(black_box(load))).unwrap();
                    cable.natural_modes(&st, Some(load), 3).unwrap()
                });
            },
        );
        group.bench_function(format!("coupled_in_plane_modes 4, {n} segments"), |b| {
            b.iter(|| {
                cable
                    .coupled_in_plane_modes(black_box(&body), s, 4)
                    .unwrap()
            });
        });
    }
    group.finish();
}

/// Issue 17 item 3: `cableride modes --along-span 100` on ASTER570 (the Table 7 robot and span,
/// 100 segments, 6 modes of each family): the coupled map of 100 positions, target ≤ 1 s.
fn coupled_map(c: &mut Criterion) {
    use cableride::scenario::Scenario;
    use cableride::scenario::modes::{ModesRequest, coupled_modes_for_scenario};
    let mut group = c.benchmark_group("coupled modes map (Table 7 robot and span)");
    group.sample_size(10);
    for (conductor, segments) in [("aster570", 100usize), ("aster570", 200), ("rod", 100)] {
        let mut scenario = Scenario::default();
        scenario
            .apply_overrides(
                [
                    format!("cable.conductor={conductor}"),
                    format!("cable.segments={segments}"),
                ]
                .iter()
                .map(String::as_str),
            )
            .unwrap();
        let request = ModesRequest {
            at_x: None,
            along_span: Some(100),
            count: 6,
        };
        group.bench_function(
            format!("100 positions, {conductor}, {segments} segments, 6+6 modes"),
            |b| b.iter(|| coupled_modes_for_scenario(black_box(&scenario), &request).unwrap()),
        );
    }
    group.finish();
}

/// Issue 17, two-way coupled dynamics: one nonlinear free response of the Table 7 robot rocking
/// on ASTER570 (137 m span, 2.5 m sag, robot at s = L0/3; 0.01 rad and a 30 N preload released;
/// 20 s at 0.01 s steps).
fn coupled_free_response(c: &mut Criterion) {
    use cableride::cable::lumped::{CoupledInitial, CoupledSettings, RockingBody};
    let elastic = ElasticCatenary::from_span_sag(&aster570(), 137.0, 2.5).unwrap();
    let robot = cableride::robot::RobotParameters::table7();
    let body = RockingBody {
        mass: robot.m_t + robot.m_act,
        moment: robot.restoring_moment(robot.l_act),
        inertia: robot.inertia(robot.l_act),
    };
    let s = elastic.unstretched_length() / 3.0;
    let initial = CoupledInitial {
        rocking_angle_rad: 0.01,
        pivot_preload_n: 30.0,
        lock_rocking: false,
    };
    let settings = CoupledSettings {
        duration: 20.0,
        max_step: 0.01,
        ..Default::default()
    };
    let mut group = c.benchmark_group("coupled free response (ASTER570, s = L0/3, 20 s)");
    group.sample_size(10);
    for n in [100usize, 200] {
        let cable = LumpedCable::from_elastic(&elastic, n, 0.0, 0.0).unwrap();
        group.bench_function(format!("2000 steps of 0.01 s, {n} segments"), |b| {
            b.iter(|| {
                cable
                    .coupled_free_response(black_box(&body), s, &initial, &settings)
                    .unwrap()
            });
        });
    }
    group.finish();
}

/// Issue 17's target: one coupled ride (`cable.model = "coupled"`, physics.md §18) of the
/// Table 7 robot, the thesis's 3 m move (0.3 m/s, 1 m/s², unshaped) ending at the far clamp of
/// the Table 7 cable (273.08 m span, 9.7 m sag) in ASTER570, 200 segments, 0.01 s steps, with
/// 3.2 s (1.5 rocking periods) after the move: ≤ 1 s.
fn coupled_ride(c: &mut Criterion) {
    use cableride::cable::lumped::{CoupledRideSettings, RockingBody};
    let elastic = ElasticCatenary::from_span_sag(&aster570(), 273.08, 9.7).unwrap();
    let robot = cableride::robot::RobotParameters::table7();
    let body = RockingBody {
        mass: robot.m_t + robot.m_act,
        moment: robot.restoring_moment(robot.l_act),
        inertia: robot.inertia(robot.l_act),
    };
    let command = cableride_shaping::Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
    let motion = LoadMotion::Command {
        start: elastic.unstretched_length() - 3.0,
        command,
    };
    let settings = CoupledRideSettings {
        settle_time: 3.2,
        ..Default::default()
    };
    let mut group = c.benchmark_group("coupled ride (Table 7 ride, ASTER570)");
    group.sample_size(10);
    for n in [200usize, 800] {
        let cable = LumpedCable::from_elastic(&elastic, n, 0.0, 0.0).unwrap();
        group.bench_function(format!("3 m ride + 3.2 s, {n} segments"), |b| {
            b.iter(|| {
                cable
                    .coupled_ride(black_box(&body), &motion, &settings)
                    .unwrap()
            });
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    lumped,
    standing_robot,
    coupled_map,
    coupled_free_response,
    coupled_ride
);
criterion_main!(benches);
