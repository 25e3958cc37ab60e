//! Every chart type rendered from known data, with assertions on the image itself: the axis
//! ranges hold the data, an isolated extreme survives the min/max decimation of a long series,
//! the legend box lies off the plotting area and over no plotted pixel, tick labels carry no
//! trailing ".0" or "-0", and rendering needs no system fonts.

use rotorsim_report::{
    render_cascade, render_heat_map, render_line_chart, render_orbit_chart, render_scatter_chart,
    Cascade, Frame, HeatMap, LineChart, OrbitChart, PointSet, ScatterChart, Series,
};
use std::path::{Path, PathBuf};

struct Image {
    w: u32,
    h: u32,
    rgb: Vec<[u8; 3]>,
}

impl Image {
    fn at(&self, x: i32, y: i32) -> [u8; 3] {
        self.rgb[(y as u32 * self.w + x as u32) as usize]
    }
    /// Whether a pixel within `r` of (x, y) is close to `c`.
    fn has_near(&self, (x, y): (i32, i32), r: i32, c: [u8; 3]) -> bool {
        (-r..=r).any(|dx| {
            (-r..=r).any(|dy| {
                let (px, py) = (x + dx, y + dy);
                px >= 0
                    && py >= 0
                    && (px as u32) < self.w
                    && (py as u32) < self.h
                    && close(self.at(px, py), c)
            })
        })
    }
}

fn close(a: [u8; 3], b: [u8; 3]) -> bool {
    a.iter().zip(&b).all(|(x, y)| x.abs_diff(*y) <= 40)
}

fn decode(path: &Path) -> Image {
    let decoder = png::Decoder::new(std::fs::File::open(path).expect("png written"));
    let mut reader = decoder.read_info().expect("valid png header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("valid png data");
    buf.truncate(info.buffer_size());
    let channels = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("unexpected colour type {other:?}"),
    };
    Image {
        w: info.width,
        h: info.height,
        rgb: buf.chunks(channels).map(|p| [p[0], p[1], p[2]]).collect(),
    }
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-render-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

const BLUE: [u8; 3] = [31, 119, 180];
const ORANGE: [u8; 3] = [255, 127, 14];

fn disjoint(a: (i32, i32, i32, i32), b: (i32, i32, i32, i32)) -> bool {
    a.2 <= b.0 || b.2 <= a.0 || a.3 <= b.1 || b.3 <= a.1
}

/// The legend lies outside the plotting area and no pixel of a series colour lies inside it
/// except its own swatches, which sit left of their labels: checked by counting (a swatch is
/// at most 21 px wide, 3 px tall per entry).
fn legend_is_off_the_data(f: &Frame, img: &Image, colours: &[[u8; 3]]) {
    let l = f.legend_px.expect("a legend");
    assert!(
        disjoint(l, f.plot_px),
        "legend {l:?} overlaps the plot {:?}",
        f.plot_px
    );
    for &c in colours {
        let n = (l.0..l.2)
            .flat_map(|x| (l.1..l.3).map(move |y| (x, y)))
            .filter(|&(x, y)| close(img.at(x, y), c))
            .count();
        assert!(
            n <= 3 * 22,
            "{n} pixels of {c:?} in the legend box: data drawn there?"
        );
    }
}

/// The SVG's tick labels: no trailing ".0", no "-0".
fn tick_labels_are_clean(svg: &Path) {
    let text = std::fs::read_to_string(svg).expect("svg written");
    let labels: Vec<&str> = text
        .split("</text>")
        .filter_map(|t| t.rsplit('>').next())
        .map(str::trim)
        .filter(|t| t.parse::<f64>().is_ok())
        .collect();
    assert!(labels.len() >= 6, "tick labels found: {labels:?}");
    for l in labels {
        assert!(!l.ends_with(".0"), "tick label {l}");
        assert!(
            l.parse::<f64>().is_ok_and(|v| v != 0.0 || l == "0"),
            "tick label {l}"
        );
    }
}

#[test]
fn long_series_keep_their_extremes_and_the_legend_covers_no_data() {
    // 200 000 samples of a 72 Hz ringing over 20 s (about 1 400 cycles on 800 columns, the
    // case that aliased when samples were skipped) and one spike 3 times the amplitude.
    let n = 200_000;
    let mut ring: Vec<(f64, f64)> = (0..n)
        .map(|i| {
            let t = f64::from(i) * 1e-4;
            (t, (2.0 * std::f64::consts::PI * 72.0 * t).sin())
        })
        .collect();
    let spike = (123_457, 3.0);
    ring[spike.0].1 = spike.1;
    // A second series that fills the top right corner, where a legend used to sit.
    let high: Vec<(f64, f64)> = (0..200).map(|i| (f64::from(i) * 0.1, 2.5)).collect();
    let chart = LineChart {
        title: "Test: ringing with a spike".into(),
        x_label: "t (s)".into(),
        y_label: "psi (mrad)".into(),
        series: vec![
            Series {
                label: "ringing".into(),
                points: ring.clone(),
                color: (31, 119, 180),
            },
            Series {
                label: "level".into(),
                points: high,
                color: (255, 127, 14),
            },
        ],
        marks_x: vec![2.0, 5.0],
        size: (900, 420),
    };
    let out = render_line_chart(&chart, &dir("line").join("line")).expect("renders");
    let img = decode(&out.png);
    assert_eq!((img.w, img.h), (900, 420));
    let f = out.frame;
    // Axis ranges: the data with a 5% margin.
    assert!(
        f.x_range.0 < 0.0 && f.x_range.1 > 19.999 && f.x_range.1 < 21.1,
        "{f:?}"
    );
    assert!(f.y_range.0 < -1.0 && f.y_range.0 > -1.3, "{f:?}");
    assert!(f.y_range.1 > 3.0 && f.y_range.1 < 3.3, "{f:?}");
    // The spike is drawn at its pixel; the troughs reach -1 in every tenth of the plot.
    let (sx, sy) = f.to_pixel((ring[spike.0].0, spike.1));
    assert!(
        img.has_near((sx, sy), 2, BLUE),
        "spike at ({sx}, {sy}) not drawn"
    );
    for k in 0..10 {
        let t = 1.0 + 2.0 * f64::from(k);
        let p = f.to_pixel((t, -1.0));
        assert!(img.has_near(p, 2, BLUE), "trough near t = {t} not drawn");
    }
    // The level line is visible in the top right corner.
    assert!(img.has_near(f.to_pixel((19.5, 2.5)), 2, ORANGE));
    legend_is_off_the_data(&f, &img, &[BLUE, ORANGE]);
    tick_labels_are_clean(&out.svg);
    // The title is drawn with the embedded font: dark pixels above the legend.
    let l = f.legend_px.expect("legend");
    assert!((0..l.1).any(|y| (0..img.w as i32).any(|x| img.at(x, y)[0] < 100)));
}

#[test]
fn a_single_line_gets_no_legend_and_a_constant_is_shown_against_zero() {
    let chart = LineChart {
        title: "Constant torque".into(),
        x_label: "t (s)".into(),
        y_label: "motor torque (N m)".into(),
        series: vec![Series {
            label: "torque".into(),
            points: (0..100).map(|i| (f64::from(i) * 0.2, 28.59)).collect(),
            color: (31, 119, 180),
        }],
        marks_x: Vec::new(),
        size: (800, 380),
    };
    let out = render_line_chart(&chart, &dir("const").join("torque")).expect("renders");
    assert!(out.frame.legend_px.is_none());
    assert!(out.frame.y_range.0 <= 0.0 && out.frame.y_range.1 > 28.59);
    assert!(out.frame.y_range.1 < 32.0);
    tick_labels_are_clean(&out.svg);
}

#[test]
fn orbit_chart_has_equal_axes_the_clearance_circle_and_contacts() {
    let points: Vec<(f64, f64)> = (0..720)
        .map(|i| {
            let a = f64::from(i).to_radians();
            (10.0 * a.cos(), 6.0 * a.sin())
        })
        .collect();
    let chart = OrbitChart {
        title: "Orbit".into(),
        unit: "µm".into(),
        orbits: vec![Series {
            label: "orbit".into(),
            points,
            color: (31, 119, 180),
        }],
        clearance: Some(12.0),
        contacts: vec![(0.0, -12.0)],
        size: 500,
    };
    let out = render_orbit_chart(&chart, &dir("orbit").join("orbit")).expect("renders");
    let img = decode(&out.png);
    assert_eq!((img.w, img.h), (500, 500));
    let f = out.frame;
    let (l, t, r, b) = f.plot_px;
    let per_px_x = (f.x_range.1 - f.x_range.0) / f64::from(r - l);
    let per_px_y = (f.y_range.1 - f.y_range.0) / f64::from(b - t);
    assert!(
        (per_px_x / per_px_y - 1.0).abs() < 0.02,
        "unequal axes {f:?}"
    );
    assert!(f.x_range.0 < -12.0 && f.y_range.1 > 12.0);
    assert!(img.has_near(f.to_pixel((10.0, 0.0)), 2, BLUE));
    assert!(img.has_near(f.to_pixel((0.0, 12.0)), 2, [90, 90, 90]));
    assert!(img.has_near(f.to_pixel((0.0, -12.0)), 1, [214, 39, 40]));
    legend_is_off_the_data(&f, &img, &[BLUE]);
}

#[test]
fn scatter_points_land_where_their_values_say_and_classes_get_a_legend() {
    let set = |label: &str, v: f64, color| PointSet {
        label: label.into(),
        points: (0..20).map(|i| (f64::from(i), v)).collect(),
        color,
        hollow: false,
    };
    let chart = ScatterChart {
        title: "Bifurcation".into(),
        x_label: "speed (rpm)".into(),
        y_label: "X (µm)".into(),
        sets: vec![
            set("period-1", 1.0, (31, 119, 180)),
            set("aperiodic", -1.0, (255, 127, 14)),
        ],
        equal_axes: false,
        circle: None,
        size: (700, 420),
    };
    let out = render_scatter_chart(&chart, &dir("scatter").join("s")).expect("renders");
    let img = decode(&out.png);
    let f = out.frame;
    assert!(f.x_range.0 < 0.0 && f.x_range.1 > 19.0);
    assert!(img.has_near(f.to_pixel((7.0, 1.0)), 1, BLUE));
    assert!(img.has_near(f.to_pixel((7.0, -1.0)), 1, ORANGE));
    assert!(!img.has_near(f.to_pixel((7.0, 0.0)), 3, BLUE));
    legend_is_off_the_data(&f, &img, &[BLUE, ORANGE]);
}

#[test]
fn heat_map_shades_the_largest_cell_brightest_within_its_edges() {
    let x: Vec<f64> = (0..10).map(|i| 1000.0 + 100.0 * f64::from(i)).collect();
    let y: Vec<f64> = (0..20).map(|j| -50.0 + 5.0 * f64::from(j)).collect();
    let values: Vec<Vec<f64>> = (0..10)
        .map(|i| {
            (0..20)
                .map(|j| if (i, j) == (4, 12) { 1e-5 } else { 1e-8 })
                .collect()
        })
        .collect();
    let map = HeatMap {
        title: "Waterfall".into(),
        x_label: "speed (rpm)".into(),
        y_label: "frequency (Hz)".into(),
        x,
        y,
        values,
        decades: 3.0,
        linear: false,
        value_label: "amplitude (m)".into(),
        overlays: Vec::new(),
        size: (900, 560),
    };
    let out = render_heat_map(&map, &dir("heat").join("w")).expect("renders");
    let img = decode(&out.png);
    let f = out.frame;
    assert!((f.x_range.0 - 950.0).abs() < 1e-9 && (f.x_range.1 - 1950.0).abs() < 1e-9);
    assert!((f.y_range.0 + 52.5).abs() < 1e-9 && (f.y_range.1 - 47.5).abs() < 1e-9);
    let hot = img.at(f.to_pixel((1400.0, 10.0)).0, f.to_pixel((1400.0, 10.0)).1);
    assert!(close(hot, [250, 230, 30]), "largest cell colour {hot:?}");
    let cold = img.at(f.to_pixel((1100.0, -30.0)).0, f.to_pixel((1100.0, -30.0)).1);
    assert!(close(cold, [20, 20, 90]), "floor colour {cold:?}");
    // The colour bar right of the plot shows the ramp's top colour.
    let (_, t, r, b) = f.plot_px;
    let bar = (r + 1..img.w as i32).any(|x| (t..b).any(|y| close(img.at(x, y), [250, 230, 30])));
    assert!(bar, "no colour bar");
}

#[test]
fn down_branch_rings_are_hollow_and_up_branch_dots_filled() {
    let set = |label: &str, v: f64, hollow| PointSet {
        label: label.into(),
        points: (0..4).map(|i| (f64::from(i) * 10.0, v)).collect(),
        color: (31, 119, 180),
        hollow,
    };
    let chart = ScatterChart {
        title: "Hysteresis".into(),
        x_label: "speed (rpm)".into(),
        y_label: "X (µm)".into(),
        sets: vec![
            set("up: period-1", 1.0, false),
            set("down: period-1", -1.0, true),
        ],
        equal_axes: false,
        circle: None,
        size: (700, 420),
    };
    let out = render_scatter_chart(&chart, &dir("rings").join("s")).expect("renders");
    let img = decode(&out.png);
    let f = out.frame;
    // Eight points in the plotting area: the largest marker (radius 4; a ring 5).
    for i in 0..4 {
        let x = f64::from(i) * 10.0;
        let (ux, uy) = f.to_pixel((x, 1.0));
        assert!(
            close(img.at(ux, uy), BLUE),
            "up dot centre {:?}",
            img.at(ux, uy)
        );
        let (dx, dy) = f.to_pixel((x, -1.0));
        assert!(
            !close(img.at(dx, dy), BLUE),
            "down ring filled at its centre"
        );
        assert!(img.has_near((dx + 5, dy), 1, BLUE), "no ring around {x}");
    }
    legend_is_off_the_data(&f, &img, &[BLUE]);
}

#[test]
fn cascade_lines_stand_on_their_speeds_and_hide_what_lies_behind_their_peaks() {
    // Three spectra over -100..100 Hz: a 1X peak of 2 µm at 1000 rpm (front), a flat line at
    // 2000 and at 3000 rpm. The peak rises 6 line spacings (6000 rpm), past both lines behind.
    let f: Vec<f64> = (0..=200).map(|i| -100.0 + f64::from(i)).collect();
    let peak: Vec<f64> = f
        .iter()
        .map(|&x| if (x - 20.0).abs() < 3.0 { 2.0 } else { 0.0 })
        .collect();
    let chart = Cascade {
        title: "Cascade".into(),
        frequency_hz: f.clone(),
        speed_rpm: vec![1000.0, 2000.0, 3000.0],
        amplitude: vec![peak, vec![0.0; f.len()], vec![0.0; f.len()]],
        unit: "µm".into(),
        peak_rows: 6.0,
        size: (900, 600),
    };
    assert!((chart.rpm_per_unit() - 3000.0).abs() < 1e-9);
    let out = render_cascade(&chart, &dir("cascade").join("c")).expect("renders");
    let img = decode(&out.png);
    let fr = out.frame;
    assert!(fr.y_range.0 < 1000.0 && fr.y_range.1 > 7000.0, "{fr:?}");
    // The peak's top at 1000 + 2 x 3000 rpm, the lines behind it where there is no peak.
    assert!(img.has_near(fr.to_pixel((20.0, 7000.0)), 2, BLUE));
    assert!(img.has_near(fr.to_pixel((-50.0, 2000.0)), 1, BLUE));
    assert!(img.has_near(fr.to_pixel((-50.0, 3000.0)), 1, BLUE));
    // Inside the peak the 2000 rpm line is hidden by the front line's white underside.
    assert!(
        !img.has_near(fr.to_pixel((20.0, 2000.0)), 1, BLUE),
        "line behind the peak shows"
    );
}
