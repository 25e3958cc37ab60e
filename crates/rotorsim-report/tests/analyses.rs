//! The analysis outputs: a steady run, a short sweep and a waterfall write their files.

use rotorsim::analysis::bifurcation::{sweep, Base, SweepParameter};
use rotorsim::analysis::steady::{run_steady, SteadyOptions};
use rotorsim::analysis::waterfall::waterfall;
use rotorsim::case::{paper_case, Case};
use rotorsim::simulate::{self, MemorySink, RunControl};
use rotorsim_report::analyses::{write_steady, write_sweep, write_waterfall};

fn temp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-analyses-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn steady_sweep_and_waterfall_write_their_data_and_plots() {
    let base = paper_case("fig9-torsion-stiff-rub").expect("case");
    let opts = SteadyOptions {
        speed_rpm: 1663.0,
        discard_revs: 50.0,
        record_revs: 50.0,
        ..SteadyOptions::default()
    };
    let r = run_steady(&base, &opts, None).expect("steady");
    // Near resonance the rotor rubs every revolution or so.
    assert!(r.record_contacts > 10, "{} contacts", r.record_contacts);
    let dir = temp("steady");
    write_steady(&r, "fig9", Some(1.7e-5), &dir).expect("written");
    for f in [
        "poincare.csv",
        "full_spectrum.csv",
        "steady.json",
        "poincare_xy.png",
        "poincare_x_xdot.svg",
        "full_spectrum.png",
    ] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let rows = std::fs::read_to_string(dir.join("poincare.csv"))
        .expect("csv")
        .lines()
        .count()
        - 1;
    assert_eq!(rows, r.poincare.len());

    // A sweep across the resonance, in parallel and by continuation; 200 discarded
    // revolutions let the free transient decay (by e^-24 at 1500 rpm).
    let opts = SteadyOptions {
        discard_revs: 200.0,
        ..opts
    };
    let values = [1500.0, 1663.0, 1900.0];
    let count = std::sync::atomic::AtomicUsize::new(0);
    let tick = || {
        count.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    };
    let file = rotorsim::case::AnyCaseFile::FourDof(Box::new(base.clone()));
    let any = Base {
        file: &file,
        source: "fig9",
        probe_node: None,
    };
    let points = sweep(&any, SweepParameter::Speed, &values, &opts, false, &tick).expect("sweep");
    assert_eq!(points.len(), 3);
    assert_eq!(count.load(std::sync::atomic::Ordering::Relaxed), 3);
    assert!(points.iter().all(|p| !p.section.is_empty()));
    assert_eq!(
        points[0].response, "period-1",
        "below resonance, no rub: {:?}",
        points[0].response
    );
    let cont =
        sweep(&any, SweepParameter::Speed, &values, &opts, true, &|| {}).expect("continuation");
    assert_eq!(cont.len(), 3);
    let dir = temp("sweep");
    write_sweep(&points, SweepParameter::Speed, "fig9", &dir).expect("written");
    assert!(dir.join("bifurcation.csv").exists() && dir.join("bifurcation.png").exists());

    // A short start-up waterfall: its strongest line follows 1X.
    let mut f = paper_case("fig8-torsion-stiff").expect("case");
    f.solver.end_time_s = 6.0;
    let case = Case::from_file(&f, "test").expect("valid");
    let mut sink = MemorySink::default();
    simulate::run(&case, &mut sink, RunControl::default()).expect("run");
    let w = waterfall(&sink.samples(), 500, 125, 100.0);
    assert!(w.time_s.len() > 10);
    let last = w.amplitude_m.last().expect("rows");
    let k = (0..last.len())
        .max_by(|&a, &b| last[a].total_cmp(&last[b]))
        .expect("max");
    let f_rot = w.speed_rpm.last().expect("speed") / 60.0;
    assert!(
        (w.frequency_hz[k] - f_rot).abs() <= 2.0 + 1e-9,
        "peak at {} Hz, 1X {} Hz",
        w.frequency_hz[k],
        f_rot
    );
    let dir = temp("waterfall");
    write_waterfall(&w, "fig8", &dir).expect("written");
    assert!(dir.join("waterfall.csv").exists() && dir.join("waterfall.png").exists());
}
