//! `rotorsim plot SWEEPDIR`: the heat map of a summary scalar over two varied parameters,
//! from a sweep folder written here with known values: the largest value shades its cell with
//! the ramp's top colour, the smallest with its bottom one, a run without a value (an invalid
//! case) is a grey cell, and the axes span the grid's cells. Random draws and unknown names
//! are refused with what is allowed.

use rotorsim::sweep::{Cell, ColumnSpec, ColumnType, Manifest, Table};
use rotorsim_report::plot::{plot_sweep_map, MapChoice, PlotRunError, SweepFolder};
use std::path::{Path, PathBuf};

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-sweepmap-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn spec(name: &str, kind: ColumnType) -> ColumnSpec {
    ColumnSpec {
        name: name.into(),
        kind,
    }
}

/// A 3 x 4 grid of clearance x friction with r_max = clearance * (1 + friction), run 5 an
/// invalid case (no value), written as `rotorsim sweep` writes it.
fn write_grid(dir: &Path, points: &[(f64, f64)]) {
    let columns = vec![
        spec("run_id", ColumnType::Int),
        spec("stator.clearance_m", ColumnType::Float),
        spec("stator.friction_coefficient", ColumnType::Float),
        spec("outcome", ColumnType::Text),
        spec("message", ColumnType::Text),
        spec("r_max_m", ColumnType::Float),
        spec("contact_count", ColumnType::Int),
    ];
    let rows = points
        .iter()
        .enumerate()
        .map(|(i, &(c, mu))| {
            let bad = i == 5;
            vec![
                Cell::Int(i as i64),
                Cell::Float(c),
                Cell::Float(mu),
                Cell::Text(if bad { "invalid-case" } else { "completed" }.into()),
                Cell::Text(String::new()),
                if bad {
                    Cell::Null
                } else {
                    Cell::Float(c * (1.0 + mu))
                },
                Cell::Int(i as i64),
            ]
        })
        .collect();
    let table = Table {
        columns: columns.clone(),
        rows,
    };
    std::fs::write(dir.join("sweep.csv"), table.to_csv()).expect("write");
    let manifest = Manifest {
        sweep_hash: "0".into(),
        runs: points.len() as u64,
        shard: "1/1".into(),
        columns,
    };
    std::fs::write(
        dir.join("sweep-manifest.json"),
        serde_json::to_string(&manifest).expect("json"),
    )
    .expect("write");
}

fn grid() -> Vec<(f64, f64)> {
    let mut p = Vec::new();
    for c in [1.5e-5, 1.6e-5, 1.7e-5] {
        for mu in [0.1, 0.2, 0.3, 0.4] {
            p.push((c, mu));
        }
    }
    p
}

fn pixel(png: &Path, (x, y): (i32, i32)) -> [u8; 3] {
    let decoder = png::Decoder::new(std::fs::File::open(png).expect("png"));
    let mut reader = decoder.read_info().expect("header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("data");
    let ch = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("colour type {other:?}"),
    };
    let i = (y as usize * info.width as usize + x as usize) * ch;
    [buf[i], buf[i + 1], buf[i + 2]]
}

fn close(a: [u8; 3], b: [u8; 3]) -> bool {
    a.iter().zip(&b).all(|(x, y)| x.abs_diff(*y) <= 12)
}

#[test]
fn heat_map_shades_the_scalar_over_the_two_varied_parameters() {
    let dir = temp("grid");
    write_grid(&dir, &grid());
    let sweep = SweepFolder::load(&dir).expect("a sweep folder");
    assert_eq!(
        sweep.varied,
        ["stator.clearance_m", "stator.friction_coefficient"]
    );
    let choice = MapChoice {
        scalar: "r_max_m".into(),
        axes: None,
    };
    let out = plot_sweep_map(&sweep, &choice, "grid", &dir.join("map")).expect("draws");
    let f = out.frame;
    // Cells are centred on the values: half a step beyond the first and last.
    assert!((f.x_range.0 - 1.45e-5).abs() < 1e-12 && (f.x_range.1 - 1.75e-5).abs() < 1e-12);
    assert!((f.y_range.0 - 0.05).abs() < 1e-12 && (f.y_range.1 - 0.45).abs() < 1e-12);
    let at = |c: f64, mu: f64| pixel(&out.png, f.to_pixel((c, mu)));
    // Largest: 1.7e-5 * 1.4; smallest: 1.5e-5 * 1.1; run 5 (1.6e-5, 0.2) has no value.
    assert!(
        close(at(1.7e-5, 0.4), [250, 230, 30]),
        "max {:?}",
        at(1.7e-5, 0.4)
    );
    assert!(
        close(at(1.5e-5, 0.1), [20, 20, 90]),
        "min {:?}",
        at(1.5e-5, 0.1)
    );
    assert!(
        close(at(1.6e-5, 0.2), [200, 200, 200]),
        "no value {:?}",
        at(1.6e-5, 0.2)
    );
    // Linear shading: 1.6e-5 * 1.3 = 2.08e-5 lies at 0.589 of the range 1.65e-5 .. 2.38e-5,
    // 0.178 of the way from the ramp's teal midpoint (30, 150, 140) to its yellow top.
    let mid = at(1.6e-5, 0.3);
    assert!(close(mid, [69, 164, 120]), "mid {mid:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn heat_map_refuses_random_draws_and_unknown_names_saying_what_is_allowed() {
    let dir = temp("refuse");
    let random: Vec<(f64, f64)> = (0..12)
        .map(|i| {
            (
                1.5e-5 + 1e-7 * f64::from(i * 7 % 12),
                0.1 + 0.013 * f64::from(i),
            )
        })
        .collect();
    write_grid(&dir, &random);
    let sweep = SweepFolder::load(&dir).expect("a sweep folder");
    let choice = |scalar: &str, axes: Option<(&str, &str)>| MapChoice {
        scalar: scalar.into(),
        axes: axes.map(|(a, b)| (a.into(), b.into())),
    };
    let message = |c: MapChoice| match plot_sweep_map(&sweep, &c, "r", &dir.join("m")) {
        Err(e @ PlotRunError::Sweep { .. }) => e.to_string(),
        other => panic!("expected a refusal, got {other:?}"),
    };
    assert!(message(choice("r_max_m", None)).contains("not on a grid"));
    let unknown = message(choice("r_max", None));
    assert!(
        unknown.contains("r_max_m") && unknown.contains("contact_count"),
        "{unknown}"
    );
    let axis = message(choice("r_max_m", Some(("speed", "stator.clearance_m"))));
    assert!(axis.contains("stator.friction_coefficient"), "{axis}");
    let _ = std::fs::remove_dir_all(&dir);
}
