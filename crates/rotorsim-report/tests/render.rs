//! Rendering works with no system fonts: the PNG is valid, of the expected size, not blank,
//! and carries text (dark pixels beyond the plotted line).

use rotorsim_report::{render_line_chart, render_orbit_chart, LineChart, OrbitChart, Series};

fn decode(path: &std::path::Path) -> (u32, u32, Vec<u8>, png::ColorType) {
    let decoder = png::Decoder::new(std::fs::File::open(path).expect("png written"));
    let mut reader = decoder.read_info().expect("valid png header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("valid png data");
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf, info.color_type)
}

/// Fraction of pixels that are not white.
fn ink(buf: &[u8], channels: usize) -> f64 {
    let px = buf.len() / channels;
    let inked = buf
        .chunks(channels)
        .filter(|p| p.iter().take(3).any(|&c| c < 250))
        .count();
    inked as f64 / px as f64
}

#[test]
fn line_chart_renders_a_valid_non_blank_png_and_svg_without_system_fonts() {
    let dir = std::env::temp_dir().join(format!("rotorsim-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let points: Vec<(f64, f64)> = (0..2000)
        .map(|i| {
            let t = f64::from(i) * 0.01;
            (t, (3.0 * t).sin() * (-0.1 * t).exp())
        })
        .collect();
    let chart = LineChart {
        title: "Test: damped sine".into(),
        x_label: "t (s)".into(),
        y_label: "Y (µm)".into(),
        series: vec![Series {
            label: "Y".into(),
            points,
            color: (31, 119, 180),
        }],
        marks_x: vec![2.0, 5.0],
        size: (800, 450),
    };
    let [png_path, svg_path] = render_line_chart(&chart, &dir.join("line")).expect("renders");
    let (w, h, buf, color) = decode(&png_path);
    assert_eq!((w, h), (800, 450));
    let channels = match color {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("unexpected colour type {other:?}"),
    };
    let ink = ink(&buf, channels);
    assert!(ink > 0.01 && ink < 0.5, "ink fraction {ink}");
    // The title text is drawn: the caption band above the plot has dark pixels.
    let caption_rows = &buf[(10 * w as usize * channels)..(30 * w as usize * channels)];
    assert!(
        caption_rows.chunks(channels).any(|p| p[0] < 100),
        "no caption text rendered"
    );
    let svg = std::fs::read_to_string(&svg_path).expect("svg written");
    assert!(
        svg.starts_with("<svg")
            && svg.contains("Test: damped sine")
            && svg.trim_end().ends_with("</svg>")
    );
}

#[test]
fn orbit_chart_renders_square_png() {
    let dir = std::env::temp_dir().join(format!("rotorsim-orbit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let points: Vec<(f64, f64)> = (0..720)
        .map(|i| {
            let a = f64::from(i).to_radians();
            (10.0 * a.cos(), 6.0 * a.sin())
        })
        .collect();
    let chart = OrbitChart {
        title: "Orbit".into(),
        unit: "µm".into(),
        points,
        clearance: Some(12.0),
        contacts: vec![(12.0, 0.0)],
        size: 500,
    };
    let [png_path, _] = render_orbit_chart(&chart, &dir.join("orbit")).expect("renders");
    let (w, h, buf, _) = decode(&png_path);
    assert_eq!((w, h), (500, 500));
    assert!(ink(&buf, buf.len() / (500 * 500)) > 0.01);
}
