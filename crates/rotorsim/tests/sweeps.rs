//! Sweeps: shards merged equal the whole sweep, resume after interruption, a changed sweep
//! file refused, failing points recorded, Monte Carlo draws independent of the sharding.

use rotorsim::sweep::{self, Cell, ColumnType, Shard, Sweep, SweepError, SweepOptions, Table};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotorsim-sweeps-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temporary folder");
    dir
}

/// fig9 briefly (no contact before 3.5 s), a 3 x 2 grid with a zipped partner, and a
/// normal draw, 2 samples per grid point: 12 runs.
const SWEEP: &str = r#"
[sweep]
samples = 2
seed = 11
[base]
paper_case = "fig9-torsion-stiff-rub"
set = { "solver.end_time_s" = 0.2, "solver.output_step_s" = 1e-3 }
[[parameter]]
key = "stator.clearance_m"
values = [1.5e-5, 1.6e-5, 1.7e-5]
[[parameter]]
key = "stator.friction_coefficient"
from = 0.1
to = 0.3
steps = 2
group = "f"
[[parameter]]
key = "rotor.torsional_damping_ratio"
values = [1e-3, 2e-3]
group = "f"
[[parameter]]
key = "rotor.unbalance_mass_kg"
distribution = "normal"
mean = 1e-4
std = 1e-5
"#;

fn sweep_of(text: &str) -> Sweep {
    Sweep::from_text(text, Path::new("test-sweep.toml")).expect("a valid sweep file")
}

fn run(sweep: &Sweep, dir: &Path, shard: Shard) -> sweep::SweepReport {
    let opts = SweepOptions {
        out_dir: dir.to_path_buf(),
        shard,
        threads: Some(2),
        ..Default::default()
    };
    sweep::run_sweep(sweep, &opts).expect("the sweep runs")
}

/// The table without its wall-clock columns, which differ between any two runs.
fn physics(table: &Table) -> Table {
    let keep: Vec<usize> = (0..table.columns.len())
        .filter(|&i| !sweep::WALL_CLOCK_COLUMNS.contains(&table.columns[i].name.as_str()))
        .collect();
    Table {
        columns: keep.iter().map(|&i| table.columns[i].clone()).collect(),
        rows: table
            .rows
            .iter()
            .map(|r| keep.iter().map(|&i| r[i].clone()).collect())
            .collect(),
    }
}

fn read_csv(dir: &Path, table: &Table) -> Table {
    let text = std::fs::read_to_string(dir.join("sweep.csv")).expect("sweep.csv");
    Table::from_csv(&text, &table.columns, "sweep.csv").expect("sweep.csv parses")
}

#[test]
fn three_shards_merged_equal_the_whole_sweep_row_for_row() {
    let sweep = sweep_of(SWEEP);
    assert_eq!(sweep.len(), 12);
    let root = tmp("shards");
    let whole = run(&sweep, &root.join("whole"), Shard::default())
        .table
        .expect("a table");
    assert_eq!(whole.rows.len(), 12);
    let mut dirs = Vec::new();
    for k in 1..=3 {
        let dir = root.join(format!("shard-{k}"));
        let report = run(&sweep, &dir, Shard { k, n: 3 });
        assert_eq!(report.points, 4, "12 runs in 3 interleaved shards");
        dirs.push(dir);
    }
    // Any order of the folders.
    dirs.reverse();
    let merged = sweep::merge(&dirs, &root.join("merged"))
        .expect("the shards merge")
        .table;
    assert_eq!(physics(&merged), physics(&whole));
    // The files say the same as the tables returned, Parquet with its types.
    assert_eq!(read_csv(&root.join("merged"), &merged), merged);
    let parquet = Table::from_parquet(&root.join("merged/sweep.parquet")).expect("sweep.parquet");
    assert_eq!(parquet, merged);
    let kind = |name: &str| parquet.columns[parquet.column_index(name).expect(name)].kind;
    assert_eq!(kind("run_id"), ColumnType::Int);
    assert_eq!(kind("stator.clearance_m"), ColumnType::Float);
    assert_eq!(kind("outcome"), ColumnType::Text);
    assert_eq!(kind("contact_count"), ColumnType::Int);
    // The grid is in order: the first parameter slowest, the Monte Carlo sample fastest.
    let c = merged
        .column_index("stator.clearance_m")
        .expect("clearance column");
    let f = merged
        .column_index("stator.friction_coefficient")
        .expect("friction column");
    let z = merged
        .column_index("rotor.torsional_damping_ratio")
        .expect("zipped column");
    assert_eq!(merged.rows[0][c], Cell::Float(1.5e-5));
    assert_eq!(merged.rows[4][c], Cell::Float(1.6e-5));
    assert_eq!(merged.rows[2][f], Cell::Float(0.3));
    assert_eq!(
        merged.rows[2][z],
        Cell::Float(2e-3),
        "a group varies together"
    );
    assert!(merged
        .rows
        .iter()
        .all(|r| r[merged.column_index("outcome").expect("outcome")]
            == Cell::Text("completed".into())));

    // A shard left out, or given twice, is refused.
    let missing = sweep::merge(&dirs[..2], &root.join("bad"));
    assert!(
        matches!(missing, Err(SweepError::Merge(ref m)) if m.contains("missing")),
        "{missing:?}"
    );
    let doubled = sweep::merge(&[dirs[0].clone(), dirs[0].clone()], &root.join("bad"));
    assert!(
        matches!(doubled, Err(SweepError::Merge(ref m)) if m.contains("in both")),
        "{doubled:?}"
    );
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn an_interrupted_sweep_resumed_gives_the_same_table() {
    let sweep = sweep_of(SWEEP);
    let root = tmp("resume");
    let whole = run(&sweep, &root.join("whole"), Shard::default())
        .table
        .expect("a table");
    let dir = root.join("interrupted");
    let flag = AtomicBool::new(false);
    // Raise the interruption after the third point, as Ctrl-C would.
    let progress = |done: usize, _: usize| {
        if done >= 3 {
            flag.store(true, Ordering::SeqCst);
        }
    };
    let opts = SweepOptions {
        out_dir: dir.clone(),
        threads: Some(1),
        interrupt: Some(&flag),
        progress: Some(&progress),
        ..Default::default()
    };
    let first = sweep::run_sweep(&sweep, &opts).expect("the interrupted sweep returns");
    assert!(first.interrupted);
    assert!(
        first.table.is_none() && !dir.join("sweep.csv").exists(),
        "no table until complete"
    );
    assert_eq!(first.ran, 3);
    let resumed = run(&sweep, &dir, Shard::default());
    assert_eq!(
        (resumed.skipped, resumed.ran),
        (3, 9),
        "the resumed sweep runs only what is left"
    );
    assert_eq!(physics(&resumed.table.expect("a table")), physics(&whole));
    // A third run has nothing left to do and writes the same table again.
    let again = run(&sweep, &dir, Shard::default());
    assert_eq!((again.skipped, again.ran), (12, 0));
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn a_changed_sweep_file_is_refused_on_resume() {
    let root = tmp("changed");
    let sweep = sweep_of(SWEEP);
    run(&sweep, &root, Shard::default());
    let changed = sweep_of(&SWEEP.replace("1.7e-5]", "1.8e-5]"));
    let opts = SweepOptions {
        out_dir: root.clone(),
        ..Default::default()
    };
    let refused = sweep::run_sweep(&changed, &opts);
    assert!(
        matches!(refused, Err(SweepError::Changed { ref why, .. }) if why.contains("changed")),
        "{refused:?}"
    );
    // Another shard in the same folder is refused too.
    let other_shard = SweepOptions {
        out_dir: root.clone(),
        shard: Shard { k: 1, n: 2 },
        ..Default::default()
    };
    assert!(matches!(
        sweep::run_sweep(&sweep, &other_shard),
        Err(SweepError::Changed { .. })
    ));
    // --force starts over.
    let forced = SweepOptions {
        out_dir: root.clone(),
        force: true,
        threads: Some(2),
        ..Default::default()
    };
    let report = sweep::run_sweep(&changed, &forced).expect("forced");
    assert_eq!((report.skipped, report.ran), (0, 12));
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn a_failing_point_is_a_row_not_a_crash() {
    // Each value is valid alone (the check before the run passes), but the zipped pair
    // (end 1 ms, output step 10 ms) is not a valid case together: its points are
    // invalid-case rows. max_steps = 10 makes the solver fail.
    let text = r#"
[base]
paper_case = "fig9-torsion-stiff-rub"
set = { "solver.end_time_s" = 0.2 }
[[parameter]]
key = "solver.end_time_s"
values = [0.2, 1e-3]
group = "g"
[[parameter]]
key = "solver.output_step_s"
values = [1e-3, 1e-2]
group = "g"
[[parameter]]
key = "solver.max_steps"
values = [10, 100000000]
"#;
    let sweep = sweep_of(text);
    let root = tmp("failing");
    let report = run(&sweep, &root, Shard::default());
    let table = report.table.expect("a table despite the failures");
    let o = table.column_index("outcome").expect("outcome");
    let m = table.column_index("message").expect("message");
    let r = table.column_index("r_max_m").expect("r_max_m");
    let outcomes: Vec<&Cell> = table.rows.iter().map(|row| &row[o]).collect();
    let text_cell = |s: &str| Cell::Text(s.into());
    assert_eq!(
        outcomes,
        [
            &text_cell("solver-failure"),
            &text_cell("completed"),
            &text_cell("invalid-case"),
            &text_cell("invalid-case"),
        ]
    );
    assert!(
        matches!(&table.rows[2][m], Cell::Text(t) if t.contains("output_step")),
        "{:?}",
        table.rows[2][m]
    );
    assert_eq!(
        table.rows[2][r],
        Cell::Null,
        "an invalid case has no results"
    );
    assert!(
        matches!(&table.rows[0][m], Cell::Text(t) if t.contains("solver failure")),
        "{:?}",
        table.rows[0][m]
    );
    assert!(
        matches!(table.rows[0][r], Cell::Float(_)),
        "a solver failure keeps what it computed"
    );
    assert_eq!(
        report.failed.iter().map(|f| f.0).collect::<Vec<_>>(),
        [0, 2, 3]
    );
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn every_parameter_value_is_checked_before_any_point_runs() {
    let base = "[base]\npaper_case = \"fig9-torsion-stiff-rub\"\n";
    let refused = |params: &str| -> String {
        let e = Sweep::from_text(&format!("{base}{params}"), Path::new("s.toml"))
            .expect_err("refused before running");
        assert!(e.is_bad_input(), "{e}");
        e.to_string()
    };
    // A typo in a key: named, with the nearest valid key.
    let e = refused("[[parameter]]\nkey = \"stator.clearence_m\"\nvalues = [1e-5, 2e-5]");
    assert!(
        e.contains("parameter[0]") && e.contains("stator.clearence_m"),
        "{e}"
    );
    assert!(
        e.contains("nearest valid key is `stator.clearance_m`"),
        "{e}"
    );
    // A typo in the section.
    let e = refused("[[parameter]]\nkey = \"statr.clearance_m\"\nvalues = [1e-5]");
    assert!(
        e.contains("nearest valid key is `stator.clearance_m`"),
        "{e}"
    );
    // One grid value out of range, the others fine: the bad value is named.
    let e = refused(
        "[[parameter]]\nkey = \"rotor.unbalance_mass_kg\"\nvalues = [1e-4]\n[[parameter]]\nkey = \"stator.clearance_m\"\nfrom = 2e-5\nto = -1e-5\nsteps = 4",
    );
    assert!(e.contains("parameter[1]") && e.contains("= 0.0: "), "{e}");
    assert!(e.contains("must be a finite number > 0"), "{e}");
    // A long spaced grid is checked at its ends (and 62 values between): its bad last value
    // is found, and a million-step grid is checked at once.
    let started = std::time::Instant::now();
    let e = refused(
        "[[parameter]]\nkey = \"stator.clearance_m\"\nfrom = 2e-5\nto = 0.0\nsteps = 1000000",
    );
    assert!(e.contains("= 0.0: "), "{e}");
    Sweep::from_text(
        &format!("{base}[[parameter]]\nkey = \"stator.clearance_m\"\nfrom = 2e-5\nto = 1e-5\nsteps = 1000000"),
        Path::new("s.toml"),
    )
    .expect("a valid million-step grid");
    eprintln!("two million-step grids checked in {:?}", started.elapsed());
    // A value that needs its zipped partner passes: constant torque with its torque.
    Sweep::from_text(
        &format!("{base}[[parameter]]\nkey = \"drive.profile\"\nvalues = [\"ramp\", \"constant-torque\"]\ngroup = \"d\"\n[[parameter]]\nkey = \"drive.torque_nm\"\nvalues = [1.0, 5.0]\ngroup = \"d\""),
        Path::new("s.toml"),
    )
    .expect("constant torque zipped with its torque");
    // A value of the wrong type.
    let e = refused("[[parameter]]\nkey = \"stator.clearance_m\"\nvalues = [\"wide\", \"narrow\"]");
    assert!(e.contains("parameter[0]") && e.contains("wide"), "{e}");
    // A uniform draw whose range leaves the allowed one.
    let e = refused(
        "[sweep]\nsamples = 3\n[[parameter]]\nkey = \"stator.friction_coefficient\"\ndistribution = \"uniform\"\nlow = 0.1\nhigh = 5.0",
    );
    assert!(
        e.contains("friction_coefficient") && e.contains("= 5"),
        "{e}"
    );
    // A normal draw: mean +- 6.1 std must stay allowed (a negative clearance 1e-9 of the
    // time is refused); a narrower one is accepted.
    let normal = |std: f64| {
        format!("[sweep]\nsamples = 3\n[[parameter]]\nkey = \"stator.clearance_m\"\ndistribution = \"normal\"\nmean = 1.6e-5\nstd = {std:e}")
    };
    let e = refused(&normal(3e-6));
    assert!(e.contains("clearance"), "{e}");
    Sweep::from_text(&format!("{base}{}", normal(2e-6)), Path::new("s.toml"))
        .expect("6.1 std of 2e-6 stay above 0");
}

#[test]
fn monte_carlo_draws_are_equal_across_shard_counts() {
    let text = r#"
[sweep]
samples = 10
seed = 2024
[base]
paper_case = "fig9-torsion-stiff-rub"
set = { "solver.end_time_s" = 0.02 }
[[parameter]]
key = "stator.clearance_m"
values = [1.5e-5, 1.7e-5]
[[parameter]]
key = "stator.friction_coefficient"
distribution = "uniform"
low = 0.1
high = 0.3
[[parameter]]
key = "rotor.unbalance_mass_kg"
distribution = "lognormal"
mu = -9.2
sigma = 0.1
"#;
    let sweep = sweep_of(text);
    let root = tmp("draws");
    let reference = run(&sweep, &root.join("n1"), Shard::default())
        .table
        .expect("a table");
    let params = 1..=3;
    for n in [2, 3, 7] {
        let dirs: Vec<PathBuf> = (1..=n).map(|k| root.join(format!("n{n}-{k}"))).collect();
        for (k, d) in dirs.iter().enumerate() {
            run(&sweep, d, Shard { k: k as u64 + 1, n });
        }
        let merged = sweep::merge(&dirs, &root.join(format!("n{n}")))
            .expect("merge")
            .table;
        for (a, b) in merged.rows.iter().zip(&reference.rows) {
            assert_eq!(
                a[params.clone()],
                b[params.clone()],
                "run {:?} with {n} shards",
                a[0]
            );
        }
    }
    let f = reference
        .column_index("stator.friction_coefficient")
        .expect("friction");
    let mus: Vec<f64> = reference
        .rows
        .iter()
        .map(|r| match r[f] {
            Cell::Float(x) => x,
            _ => f64::NAN,
        })
        .collect();
    assert!(mus.iter().all(|&x| (0.1..0.3).contains(&x)), "{mus:?}");
    let distinct = mus.windows(2).all(|w| (w[0] - w[1]).abs() > 0.0);
    assert!(distinct, "every run draws its own value");
    // Another seed draws other values.
    let reseeded = sweep_of(&text.replace("seed = 2024", "seed = 2025"));
    let v0 = |s: &Sweep| s.values(0)[1].as_float();
    assert_ne!(v0(&sweep), v0(&reseeded));
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn sweep_files_are_checked_with_the_field_named() {
    let bad = |text: &str, field: &str| {
        let e = Sweep::from_text(text, Path::new("s.toml")).expect_err("refused");
        assert!(e.to_string().contains(field), "{e} should name {field}");
        assert!(e.is_bad_input());
    };
    let base = "[base]\npaper_case = \"fig9-torsion-stiff-rub\"\n";
    bad(
        &format!(
            "{base}[[parameter]]\nkey = \"a\"\nfrom = 0.0\nto = 1.0\nsteps = 3\nscale = \"log\""
        ),
        "parameter[0].from",
    );
    bad(&format!("{base}[[parameter]]\nkey = \"a\"\nvalues = [1, 2]\ngroup = \"g\"\n[[parameter]]\nkey = \"b\"\nvalues = [1]\ngroup = \"g\""), "parameter[1].group");
    bad(
        &format!("{base}[sweep]\nsamples = 4\n[[parameter]]\nkey = \"a\"\nvalues = [1]"),
        "sweep.samples",
    );
    bad(
        &format!(
            "{base}[[parameter]]\nkey = \"a\"\ndistribution = \"normal\"\nmean = 1.0\nstd = 1.0"
        ),
        "sweep.samples",
    );
    bad(
        &format!("{base}[[parameter]]\nkey = \"a\"\nvalues = [1, \"x\"]"),
        "parameter[0].values",
    );
    bad("[base]\npaper_case = \"nope\"", "base.paper_case");
    bad(
        "[base]\npaper_case = \"fig9-torsion-stiff-rub\"\nset = { \"stator.clearance_m\" = -1.0 }",
        "clearance",
    );
    // A log grid's ends are exact and its steps equal ratios.
    let log = sweep_of(&format!("{base}[[parameter]]\nkey = \"stator.clearance_m\"\nfrom = 1e-6\nto = 1e-4\nsteps = 3\nscale = \"log\""));
    let v: Vec<f64> = (0..3).filter_map(|i| log.values(i)[0].as_float()).collect();
    // Exactly the written numbers, not within rounding of them.
    assert_eq!(v[0].to_bits(), 1e-6f64.to_bits());
    assert_eq!(v[2].to_bits(), 1e-4f64.to_bits());
    assert!((v[1] / 1e-5 - 1.0).abs() < 1e-12, "{v:?}");
}

#[test]
fn tables_round_trip_through_csv_text_with_commas_quotes_and_gaps() {
    use rotorsim::sweep::ColumnSpec;
    let columns = vec![
        ColumnSpec {
            name: "run_id".into(),
            kind: ColumnType::Int,
        },
        ColumnSpec {
            name: "note".into(),
            kind: ColumnType::Text,
        },
        ColumnSpec {
            name: "x".into(),
            kind: ColumnType::Float,
        },
        ColumnSpec {
            name: "flag".into(),
            kind: ColumnType::Bool,
        },
    ];
    let table = Table {
        columns,
        rows: vec![
            vec![
                Cell::Int(0),
                Cell::Text("a, \"b\"\nc".into()),
                Cell::Float(0.1 + 0.2),
                Cell::Bool(true),
            ],
            vec![
                Cell::Int(1),
                Cell::Text(String::new()),
                Cell::Null,
                Cell::Null,
            ],
            vec![
                Cell::Int(2),
                Cell::Null,
                Cell::Float(-1.5e-300),
                Cell::Bool(false),
            ],
        ],
    };
    let back = Table::from_csv(&table.to_csv(), &table.columns, "t.csv").expect("parses");
    assert_eq!(back, table);
}

/// A finite-element base case: the paper's rotor as 8 elements with the fig9 stator at the
/// disk, two clearances through the first contacts, 2 shards.
fn fe_sweep(params: &str) -> Result<Sweep, SweepError> {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/rotors");
    let text = format!(
        "[base]\ncase = \"jeffcott-fe-rub.toml\"\nset = {{ \"solver.end_time_s\" = 4.0 }}\n{params}"
    );
    Sweep::from_text(&text, &examples.join("fe-sweep.toml"))
}

#[test]
fn a_finite_element_sweep_gives_the_rows_of_its_runs() {
    let sweep =
        fe_sweep("[[parameter]]\nkey = \"stator[0].clearance_m\"\nvalues = [1.6e-5, 1.7e-5]")
            .expect("a finite-element base is a sweep's base");
    let root = tmp("fe-shards");
    let dirs: Vec<PathBuf> = (1..=2)
        .map(|k| {
            let dir = root.join(format!("shard-{k}"));
            run(&sweep, &dir, Shard { k, n: 2 });
            dir
        })
        .collect();
    let table = sweep::merge(&dirs, &root.join("merged"))
        .expect("the shards merge")
        .table;
    let col = |name: &str| table.column_index(name).expect(name);
    let float = |row: &[Cell], name: &str| match row[col(name)] {
        Cell::Float(v) => v,
        ref other => panic!("{name}: {other:?}"),
    };
    for (i, clearance) in [1.6e-5, 1.7e-5].into_iter().enumerate() {
        let row = &table.rows[i];
        assert_eq!(row[col("outcome")], Cell::Text("completed".into()));
        // The row is the run of the same case with the same override, as `rotorsim run
        // --set` makes it.
        let case = rotorsim::case::AnyCaseFile::parse_text(
            &std::fs::read_to_string(
                Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("../../examples/rotors/jeffcott-fe-rub.toml"),
            )
            .expect("the example"),
            "jeffcott-fe-rub.toml",
        )
        .and_then(|c| {
            c.with_overrides(
                &[
                    "solver.end_time_s=4.0".into(),
                    format!("stator[0].clearance_m={clearance}"),
                ],
                "jeffcott-fe-rub.toml",
            )
        })
        .and_then(|c| c.validate("jeffcott-fe-rub.toml"))
        .expect("the case");
        let direct = rotorsim::simulate::run_case(
            &case,
            &mut rotorsim::simulate::NullSink,
            rotorsim::simulate::RunControl::default(),
        )
        .expect("the run")
        .summary;
        assert_eq!(float(row, "r_max_m").to_bits(), direct.r_max_m.to_bits());
        assert_eq!(
            row[col("contact_count")],
            Cell::Int(direct.contact_count as i64)
        );
        // The row's varied value is the stator the run saw: the deepest penetration is the
        // largest radius beyond that clearance (the contact is at the probed disk node).
        assert!(direct.contact_count > 0, "the clearance is reached by 4 s");
        let depth = float(row, "r_max_m") - clearance;
        assert!(
            (float(row, "max_penetration_m") - depth).abs() < 1e-12 * clearance,
            "penetration {} vs R_max - clearance {depth}",
            float(row, "max_penetration_m")
        );
    }
    // A point crosses a process boundary as TOML (Python's executors, Dask) with its
    // finite-element base, and gives the same row.
    let point = sweep.point(1);
    let back = sweep::Point::from_toml(&point.to_toml().expect("TOML")).expect("reads back");
    assert_eq!(back, point);
    let sweep::PointResult::Row(row) = back.run(None, None).expect("runs") else {
        panic!("not interrupted");
    };
    assert_eq!(
        physics_row(&table, &row),
        physics_row(&table, &table.rows[1])
    );
    let _ = std::fs::remove_dir_all(&root);
}

fn physics_row(table: &Table, row: &[Cell]) -> Vec<Cell> {
    table
        .columns
        .iter()
        .zip(row)
        .filter(|(c, _)| !sweep::WALL_CLOCK_COLUMNS.contains(&c.name.as_str()))
        .map(|(_, v)| v.clone())
        .collect()
}

#[test]
fn a_finite_element_sweep_key_typo_is_refused_with_the_nearest_key() {
    let e = fe_sweep("[[parameter]]\nkey = \"stator[0].clearence_m\"\nvalues = [1.6e-5]")
        .expect_err("refused before running");
    assert!(e.is_bad_input(), "{e}");
    let e = e.to_string();
    assert!(
        e.contains("nearest valid key is `stator[0].clearance_m`"),
        "{e}"
    );
    // A value out of range for the finite-element rules is refused too.
    let e =
        fe_sweep("[[parameter]]\nkey = \"stator[0].friction_coefficient\"\nvalues = [0.2, -0.1]")
            .expect_err("refused")
            .to_string();
    assert!(
        e.contains("parameter[0]") && e.contains("friction_coefficient"),
        "{e}"
    );
}
