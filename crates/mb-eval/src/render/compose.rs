//! Labelled layouts of renders and colour bars.

use image::RgbImage;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::colormap::Colormap;
use crate::error::EvalError;
use crate::fonts::{ensure_fonts, FONT_FAMILY};
use crate::plots::format_tick;

/// `image` scaled down by the whole factor `k` (1 returns a copy; each output pixel weighs the
/// source pixels under it), for a composite of panels that are also kept at full size.
pub fn downscale(image: &RgbImage, k: u32) -> RgbImage {
    let k = k.max(1);
    let (w, h) = ((image.width() / k).max(1), (image.height() / k).max(1));
    image::imageops::resize(image, w, h, image::imageops::FilterType::Triangle)
}

/// Anchor of [`draw_text`]'s position.
fn anchor(centered: bool) -> Pos {
    if centered {
        Pos::new(HPos::Center, VPos::Center)
    } else {
        Pos::new(HPos::Left, VPos::Center)
    }
}

/// Draw `text` (embedded DejaVu Sans, `size` px) onto `image` at pixel `(x, y)`: the text's
/// vertical centre at `y`, and its centre (`centered`) or left end at `x`.
///
/// # Errors
/// [`EvalError::Draw`] if plotters fails (it does not for in-bounds text).
pub fn draw_text(
    image: &mut RgbImage,
    text: &str,
    (x, y): (i32, i32),
    size: u32,
    color: [u8; 3],
    centered: bool,
) -> Result<(), EvalError> {
    ensure_fonts()?;
    let (w, h) = image.dimensions();
    let buf: &mut [u8] = image;
    let root = BitMapBackend::with_buffer(buf, (w, h)).into_drawing_area();
    let rgb = RGBColor(color[0], color[1], color[2]);
    let style = TextStyle::from((FONT_FAMILY, size as f64).into_font())
        .color(&rgb)
        .pos(anchor(centered));
    let err = |e: String| EvalError::Draw {
        what: format!("text `{text}`"),
        message: e,
    };
    root.draw(&Text::new(text.to_string(), (x, y), style))
        .map_err(|e| err(format!("{e:?}")))?;
    root.present().map_err(|e| err(format!("{e:?}")))?;
    Ok(())
}

const LABEL_H: u32 = 46;
const GAP: u32 = 10;

/// Panels in a row, each with its label centred above it (the paper's visual comparison).
///
/// # Errors
/// As [`compose_grid`].
pub fn compose_side_by_side<S: AsRef<str>>(
    panels: &[(S, RgbImage)],
) -> Result<RgbImage, EvalError> {
    compose_grid(panels, panels.len().max(1))
}

/// Panels in a grid of `columns`, row by row, each labelled; cells are as large as the largest
/// panel and panels are centred in them. White background, 10 px gaps.
///
/// # Errors
/// [`EvalError::InvalidParameter`] for no panel, zero columns or a result over 16384 px.
pub fn compose_grid<S: AsRef<str>>(
    panels: &[(S, RgbImage)],
    columns: usize,
) -> Result<RgbImage, EvalError> {
    if panels.is_empty() || columns == 0 {
        return Err(EvalError::InvalidParameter {
            name: "panels",
            value: format!("{} panels, {columns} columns", panels.len()),
            reason: "need at least one panel and one column",
        });
    }
    let cw = panels.iter().map(|p| p.1.width()).max().unwrap_or(1);
    let ch = panels.iter().map(|p| p.1.height()).max().unwrap_or(1);
    let cols = columns.min(panels.len()) as u32;
    let rows = panels.len().div_ceil(columns) as u32;
    let w = cols * cw + (cols + 1) * GAP;
    let h = rows * (ch + LABEL_H) + (rows + 1) * GAP;
    if w > 16384 || h > 16384 {
        return Err(EvalError::InvalidParameter {
            name: "panels",
            value: format!("{w}x{h} px"),
            reason: "the composite would exceed 16384 px; use more rows (compose_grid) or smaller panels",
        });
    }
    let mut out = RgbImage::from_pixel(w, h, image::Rgb([255, 255, 255]));
    for (k, (label, img)) in panels.iter().enumerate() {
        let (c, r) = (k as u32 % cols, k as u32 / cols);
        let x0 = GAP + c * (cw + GAP);
        let y0 = GAP + r * (ch + LABEL_H + GAP);
        let ox = x0 + (cw - img.width()) / 2;
        let oy = y0 + LABEL_H + (ch - img.height()) / 2;
        image::imageops::replace(&mut out, img, ox as i64, oy as i64);
        // Thin frame around the panel.
        let frame = image::Rgb([200, 200, 200]);
        for x in ox.saturating_sub(1)..(ox + img.width() + 1).min(w) {
            out.put_pixel(x, oy.saturating_sub(1), frame);
            if oy + img.height() < h {
                out.put_pixel(x, oy + img.height(), frame);
            }
        }
        for y in oy.saturating_sub(1)..(oy + img.height() + 1).min(h) {
            out.put_pixel(ox.saturating_sub(1), y, frame);
            if ox + img.width() < w {
                out.put_pixel(ox + img.width(), y, frame);
            }
        }
        draw_text(
            &mut out,
            label.as_ref(),
            ((x0 + cw / 2) as i32, (y0 + LABEL_H / 2) as i32),
            26,
            [20, 20, 20],
            true,
        )?;
    }
    Ok(out)
}

/// `image` with a vertical colour bar on its right: `colormap` from `min` (bottom) to `max`
/// (top), five tick values and `label` (e.g. `"temperature (°C)"`) above it.
///
/// # Errors
/// [`EvalError::InvalidParameter`] for an image shorter than 120 px.
pub fn add_color_bar(
    image: &RgbImage,
    colormap: Colormap,
    min: f64,
    max: f64,
    label: &str,
) -> Result<RgbImage, EvalError> {
    let (w, h) = image.dimensions();
    if h < 120 {
        return Err(EvalError::InvalidParameter {
            name: "image height",
            value: h.to_string(),
            reason: "a colour bar needs an image at least 120 px high",
        });
    }
    let extra = 190u32;
    let mut out = RgbImage::from_pixel(w + extra, h, image::Rgb([255, 255, 255]));
    image::imageops::replace(&mut out, image, 0, 0);
    let (bx0, bx1) = (w + 30, w + 60);
    let (by0, by1) = (60u32, h - 30);
    for y in by0..=by1 {
        let t = (by1 - y) as f64 / (by1 - by0) as f64;
        let c = colormap.map(t);
        for x in bx0..=bx1 {
            out.put_pixel(x, y, image::Rgb(c));
        }
    }
    for x in bx0 - 1..=bx1 + 1 {
        out.put_pixel(x, by0 - 1, image::Rgb([60, 60, 60]));
        out.put_pixel(x, by1 + 1, image::Rgb([60, 60, 60]));
    }
    for y in by0 - 1..=by1 + 1 {
        out.put_pixel(bx0 - 1, y, image::Rgb([60, 60, 60]));
        out.put_pixel(bx1 + 1, y, image::Rgb([60, 60, 60]));
    }
    for k in 0..5 {
        let t = k as f64 / 4.0;
        let y = by1 as f64 - t * (by1 - by0) as f64;
        for x in bx1 + 1..bx1 + 8 {
            out.put_pixel(x, y.round() as u32, image::Rgb([60, 60, 60]));
        }
        let v = min + t * (max - min);
        draw_text(
            &mut out,
            &format_tick(v),
            ((bx1 + 12) as i32, y.round() as i32),
            18,
            [20, 20, 20],
            false,
        )?;
    }
    draw_text(
        &mut out,
        label,
        ((w + extra / 2) as i32 - 10, 30),
        18,
        [20, 20, 20],
        true,
    )?;
    Ok(out)
}
