//! Linear-RGB colour, the only colour space shading happens in.
//!
//! Light adds linearly: two lamps give the sum of their radiances, and a surface reflects
//! a fixed fraction of what falls on it. Both facts hold for *linear* RGB values, which is
//! why every formula of this crate takes and returns [`Rgb`]. sRGB-encoded values (what
//! 8-bit images and colour pickers hold) are perceptually spaced, not proportional to
//! light: adding or scaling them is wrong (0.5 in sRGB is about 0.214 of the light of
//! 1.0). They live in their own type, [`Srgb8`](crate::srgb::Srgb8), and are converted
//! only at the edges: decode textures and picked colours on the way in, encode the shaded
//! result on the way out.

use super::real::{Real, Vec3};
use core::iter::Sum;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Sub, SubAssign};

/// A colour (or a per-channel factor) in linear RGB.
///
/// Used both for light colours/intensities (any value ≥ 0, HDR allowed: a light of
/// `Rgb::splat(3.0)` is three times as bright as white) and for reflectances (`ka`, `kd`,
/// `ks`, usually in [0, 1]). Channels are proportional to light energy.
///
/// Why linear: light adds linearly (two lamps give the sum of their radiances) and a
/// surface reflects a fixed fraction of what falls on it; both hold for linear values
/// only. sRGB-encoded values (8-bit images, colour pickers) are perceptually spaced:
/// adding or scaling them is wrong (0.5 in sRGB is about 0.214 of the light of 1.0). So
/// every formula of the crate takes and returns `Rgb`, and sRGB lives in its own type,
/// [`Srgb8`](crate::srgb::Srgb8), converted only at the edges.
///
/// Arithmetic is component-wise: `a + b` adds lights, `a * b` is the Hadamard product
/// `a ⊙ b` (a light seen through a reflectance), `a * s` and `a / s` scale by a scalar,
/// and an iterator of colours [`sum`](Iterator::sum)s to their total.
///
/// ```
/// use phong::Rgb;
/// let light = Rgb::new(1.0, 0.5, 0.25);
/// let kd = Rgb::splat(0.5);
/// assert_eq!(light * kd, Rgb::new(0.5, 0.25, 0.125));
/// assert_eq!(light + light, light * 2.0);
/// assert_eq!(light / 2.0, Rgb::new(0.5, 0.25, 0.125));
/// let total: Rgb = [light, light, Rgb::WHITE].into_iter().sum();
/// assert_eq!(total, Rgb::new(3.0, 2.0, 1.5));
/// ```
///
/// sRGB bytes are a different type, and the compiler keeps them apart:
///
/// ```compile_fail
/// use phong::{Rgb, srgb::Srgb8};
/// let linear = Rgb::splat(0.5);
/// let encoded = Srgb8::new(128, 128, 128);
/// let wrong = linear + encoded; // error: cannot add `Srgb8` to `Rgb`
/// ```
///
/// ```compile_fail
/// use phong::{Rgb, srgb::Srgb8};
/// let encoded: Rgb = Srgb8::new(128, 128, 128); // error: mismatched types
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
#[repr(C)]
pub struct Rgb {
    /// Red channel, linear.
    pub r: Real,
    /// Green channel, linear.
    pub g: Real,
    /// Blue channel, linear.
    pub b: Real,
}

impl Rgb {
    /// Black, `(0, 0, 0)`: no light, or a reflectance that absorbs everything.
    pub const BLACK: Rgb = Rgb::splat(0.0);
    /// White, `(1, 1, 1)`: unit light, or a reflectance that returns everything.
    pub const WHITE: Rgb = Rgb::splat(1.0);

    /// A colour from its three linear channels.
    ///
    /// Any values are stored as given (no clamping): negative or NaN channels are the
    /// caller's business; the validated constructors
    /// ([`Material::builder`](super::Material::builder)) reject them where they make no sense.
    ///
    /// ```
    /// let c = phong::Rgb::new(0.25, 0.5, 1.0);
    /// assert_eq!((c.r, c.g, c.b), (0.25, 0.5, 1.0));
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(r: Real, g: Real, b: Real) -> Rgb {
        Rgb { r, g, b }
    }

    /// A grey: all three channels equal to `v`.
    ///
    /// This is how a scalar specular reflectance `ks` (one number for all channels, as the
    /// classic model has it: the highlight takes the light's colour) becomes a colour:
    /// `Rgb::splat(ks)`.
    ///
    /// ```
    /// assert_eq!(phong::Rgb::splat(0.5), phong::Rgb::new(0.5, 0.5, 0.5));
    /// ```
    #[inline]
    #[must_use]
    pub const fn splat(v: Real) -> Rgb {
        Rgb { r: v, g: v, b: v }
    }

    /// Clamps each channel to [0, 1], as OpenGL's fixed function clamps its colours.
    ///
    /// `min(max(c, 0), 1)` per channel. A NaN channel stays NaN (it is an error upstream,
    /// and hiding it would make it harder to find); [`Srgb8::from_linear`] maps it to 0.
    ///
    /// [`Srgb8::from_linear`]: crate::srgb::Srgb8::from_linear
    ///
    /// ```
    /// use phong::Rgb;
    /// assert_eq!(Rgb::new(-0.5, 0.5, 3.0).saturate(), Rgb::new(0.0, 0.5, 1.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn saturate(self) -> Rgb {
        Rgb::new(self.r.clamp(0.0, 1.0), self.g.clamp(0.0, 1.0), self.b.clamp(0.0, 1.0))
    }

    /// The largest of the three channels: `max(r, g, b)`.
    ///
    /// Handy for error metrics (the per-channel maximum error is
    /// `(a - b).abs().max_channel()`). NaN channels are ignored unless all are NaN.
    ///
    /// ```
    /// assert_eq!(phong::Rgb::new(0.25, 0.75, 0.5).max_channel(), 0.75);
    /// ```
    #[inline]
    #[must_use]
    pub fn max_channel(self) -> Real {
        self.r.max(self.g).max(self.b)
    }

    /// The absolute value of each channel: `(|r|, |g|, |b|)`.
    ///
    /// ```
    /// use phong::Rgb;
    /// assert_eq!(Rgb::new(-0.5, 0.0, 2.0).abs(), Rgb::new(0.5, 0.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn abs(self) -> Rgb {
        Rgb::new(self.r.abs(), self.g.abs(), self.b.abs())
    }

    /// `true` when all three channels are finite (neither infinite nor NaN).
    ///
    /// ```
    /// use phong::Rgb;
    /// assert!(Rgb::WHITE.is_finite());
    /// assert!(!Rgb::new(0.0, f32::INFINITY, 0.0).is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.r.is_finite() && self.g.is_finite() && self.b.is_finite()
    }

    /// `self ⊙ k`, except that an overflowed `∞ · 0` gives 0 instead of NaN.
    ///
    /// Where a sum of finite terms has overflowed to `∞` and is then scaled by a
    /// reflectance of exactly 0, the exact product of the finite terms is 0: NaN there
    /// would turn finite input into a NaN colour. A NaN factor still gives NaN.
    #[inline(always)]
    pub(crate) fn mul_limit(self, k: Rgb) -> Rgb {
        Rgb::new(mul_limit(self.r, k.r), mul_limit(self.g, k.g), mul_limit(self.b, k.b))
    }

    /// Linear interpolation `self·(1 − t) + other·t`, per channel.
    ///
    /// `t` in [0, 1] gives the colours between (what Gouraud shading does along an edge);
    /// other values extrapolate. This form (not `self + (other − self)·t`) returns
    /// exactly `self` at `t = 0` and exactly `other` at `t = 1`, and never overflows in
    /// the difference of two large channels. NaN in either colour or in `t` gives NaN.
    ///
    /// ```
    /// use phong::Rgb;
    /// let (a, b) = (Rgb::new(0.0, 1.0, 0.5), Rgb::new(1.0, 0.0, 0.5));
    /// assert_eq!(a.lerp(b, 0.25), Rgb::new(0.25, 0.75, 0.5));
    /// assert_eq!(a.lerp(b, 1.0), b);
    /// ```
    #[inline]
    #[must_use]
    pub fn lerp(self, other: Rgb, t: Real) -> Rgb {
        self * (1.0 - t) + other * t
    }

    /// Relative luminance `Y = 0.2126·r + 0.7152·g + 0.0722·b` of a linear colour.
    ///
    /// The coefficients are the `Y` row of the linear-RGB → CIE XYZ matrix for the
    /// Rec. 709 primaries and D65 white, which sRGB shares: ITU-R BT.709-6 §3 and
    /// IEC 61966-2-1 (sRGB). They sum to 1, so `WHITE` has luminance 1. Only meaningful
    /// for linear values: applied to sRGB-encoded numbers it gives "luma", a different
    /// quantity. In the units of the channels (HDR allowed); NaN in, NaN out.
    ///
    /// ```
    /// use phong::Rgb;
    /// assert_eq!(Rgb::new(0.0, 1.0, 0.0).luminance(), 0.7152);
    /// assert!((Rgb::WHITE.luminance() - 1.0).abs() < 1e-6);
    /// // By hand: 0.2126·0.5 + 0.7152·0.25 + 0.0722·1.0 = 0.1063 + 0.1788 + 0.0722 = 0.3573.
    /// assert!((Rgb::new(0.5, 0.25, 1.0).luminance() - 0.3573).abs() < 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn luminance(self) -> Real {
        0.2126 * self.r + 0.7152 * self.g + 0.0722 * self.b
    }

    /// `true` when any channel is NaN.
    ///
    /// ```
    /// assert!(phong::Rgb::new(0.0, f32::NAN, 0.0).is_nan());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_nan(self) -> bool {
        self.r.is_nan() || self.g.is_nan() || self.b.is_nan()
    }
}

/// `a·b`, with the NaN of `∞ · 0` (non-NaN factors) replaced by 0.
#[inline(always)]
pub(crate) fn mul_limit(a: Real, b: Real) -> Real {
    let p = a * b;
    if p.is_nan() && !a.is_nan() && !b.is_nan() { 0.0 } else { p }
}

impl Add for Rgb {
    type Output = Rgb;
    /// Channel-wise sum: the light of two sources together.
    #[inline]
    fn add(self, o: Rgb) -> Rgb {
        Rgb::new(self.r + o.r, self.g + o.g, self.b + o.b)
    }
}

impl AddAssign for Rgb {
    #[inline]
    fn add_assign(&mut self, o: Rgb) {
        *self = *self + o;
    }
}

impl Sub for Rgb {
    type Output = Rgb;
    /// Channel-wise difference (for error images and comparisons).
    #[inline]
    fn sub(self, o: Rgb) -> Rgb {
        Rgb::new(self.r - o.r, self.g - o.g, self.b - o.b)
    }
}

impl SubAssign for Rgb {
    #[inline]
    fn sub_assign(&mut self, o: Rgb) {
        *self = *self - o;
    }
}

impl Mul for Rgb {
    type Output = Rgb;
    /// Channel-wise (Hadamard) product `a ⊙ b`: a light filtered by a reflectance.
    #[inline]
    fn mul(self, o: Rgb) -> Rgb {
        Rgb::new(self.r * o.r, self.g * o.g, self.b * o.b)
    }
}

impl MulAssign for Rgb {
    #[inline]
    fn mul_assign(&mut self, o: Rgb) {
        *self = *self * o;
    }
}

impl Mul<Real> for Rgb {
    type Output = Rgb;
    /// Scales every channel by `s`.
    #[inline]
    fn mul(self, s: Real) -> Rgb {
        Rgb::new(self.r * s, self.g * s, self.b * s)
    }
}

impl Mul<Rgb> for Real {
    type Output = Rgb;
    /// Scales every channel by `self`.
    #[inline]
    fn mul(self, c: Rgb) -> Rgb {
        c * self
    }
}

impl MulAssign<Real> for Rgb {
    #[inline]
    fn mul_assign(&mut self, s: Real) {
        *self = *self * s;
    }
}

impl Div<Real> for Rgb {
    type Output = Rgb;
    /// Divides every channel by `s` (an average: `sum / count`). `s = 0` gives ±∞ or NaN
    /// per channel, as IEEE division does.
    #[inline]
    fn div(self, s: Real) -> Rgb {
        Rgb::new(self.r / s, self.g / s, self.b / s)
    }
}

impl DivAssign<Real> for Rgb {
    #[inline]
    fn div_assign(&mut self, s: Real) {
        *self = *self / s;
    }
}

impl Sum for Rgb {
    /// The channel-wise total, from black: the light of all the sources together.
    fn sum<I: Iterator<Item = Rgb>>(iter: I) -> Rgb {
        iter.fold(Rgb::BLACK, Add::add)
    }
}

impl<'a> Sum<&'a Rgb> for Rgb {
    /// The channel-wise total of borrowed colours, from black.
    fn sum<I: Iterator<Item = &'a Rgb>>(iter: I) -> Rgb {
        iter.copied().sum()
    }
}

impl From<[Real; 3]> for Rgb {
    /// `[r, g, b]` to a colour.
    #[inline]
    fn from([r, g, b]: [Real; 3]) -> Rgb {
        Rgb::new(r, g, b)
    }
}

impl From<Rgb> for [Real; 3] {
    /// A colour to `[r, g, b]`.
    #[inline]
    fn from(c: Rgb) -> [Real; 3] {
        [c.r, c.g, c.b]
    }
}

impl From<Vec3> for Rgb {
    /// `x, y, z` to `r, g, b`, as shaders store colours in vectors.
    #[inline]
    fn from(v: Vec3) -> Rgb {
        Rgb::new(v.x, v.y, v.z)
    }
}

impl From<Rgb> for Vec3 {
    /// `r, g, b` to `x, y, z`.
    #[inline]
    fn from(c: Rgb) -> Vec3 {
        Vec3::new(c.r, c.g, c.b)
    }
}

#[cfg(feature = "approx")]
impl approx::AbsDiffEq for Rgb {
    type Epsilon = Real;
    fn default_epsilon() -> Real {
        Real::EPSILON
    }
    fn abs_diff_eq(&self, o: &Rgb, eps: Real) -> bool {
        self.r.abs_diff_eq(&o.r, eps) && self.g.abs_diff_eq(&o.g, eps) && self.b.abs_diff_eq(&o.b, eps)
    }
}

#[cfg(feature = "approx")]
impl approx::RelativeEq for Rgb {
    fn default_max_relative() -> Real {
        Real::EPSILON
    }
    fn relative_eq(&self, o: &Rgb, eps: Real, rel: Real) -> bool {
        self.r.relative_eq(&o.r, eps, rel) && self.g.relative_eq(&o.g, eps, rel) && self.b.relative_eq(&o.b, eps, rel)
    }
}

#[cfg(feature = "approx")]
impl approx::UlpsEq for Rgb {
    fn default_max_ulps() -> u32 {
        4
    }
    fn ulps_eq(&self, o: &Rgb, eps: Real, ulps: u32) -> bool {
        self.r.ulps_eq(&o.r, eps, ulps) && self.g.ulps_eq(&o.g, eps, ulps) && self.b.ulps_eq(&o.b, eps, ulps)
    }
}

// Hand-worked cases: every value below is exact in binary floating point.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_is_component_wise() {
        let a = Rgb::new(1.0, 2.0, 4.0);
        let b = Rgb::new(0.5, 0.25, 0.125);
        assert_eq!(a + b, Rgb::new(1.5, 2.25, 4.125));
        assert_eq!(a - b, Rgb::new(0.5, 1.75, 3.875));
        assert_eq!(a * b, Rgb::new(0.5, 0.5, 0.5));
        assert_eq!(a * 0.5, Rgb::new(0.5, 1.0, 2.0));
        assert_eq!(0.5 * a, a * 0.5);
        let mut c = a;
        c += b;
        c -= b;
        c *= b;
        c *= 2.0;
        assert_eq!(c, Rgb::splat(1.0));
        assert_eq!(a / 2.0, Rgb::new(0.5, 1.0, 2.0));
        c /= 4.0;
        assert_eq!(c, Rgb::splat(0.25));
    }

    #[test]
    fn sum_lerp_and_luminance_by_hand() {
        let parts = [Rgb::new(1.0, 0.0, 0.5), Rgb::new(0.5, 2.0, 0.25), Rgb::new(0.25, 0.5, 0.25)];
        assert_eq!(parts.iter().sum::<Rgb>(), Rgb::new(1.75, 2.5, 1.0));
        assert_eq!(parts.into_iter().sum::<Rgb>(), Rgb::new(1.75, 2.5, 1.0));
        assert_eq!(core::iter::empty::<Rgb>().sum::<Rgb>(), Rgb::BLACK);
        let (a, b) = (Rgb::new(1.0, 0.0, 4.0), Rgb::new(0.0, 1.0, 2.0));
        assert_eq!(a.lerp(b, 0.0), a);
        assert_eq!(a.lerp(b, 1.0), b);
        assert_eq!(a.lerp(b, 0.5), Rgb::new(0.5, 0.5, 3.0));
        // One channel at a time isolates each coefficient.
        assert_eq!(Rgb::new(1.0, 0.0, 0.0).luminance(), 0.2126);
        assert_eq!(Rgb::new(0.0, 1.0, 0.0).luminance(), 0.7152);
        assert_eq!(Rgb::new(0.0, 0.0, 1.0).luminance(), 0.0722);
    }

    #[test]
    fn conversions_round_trip() {
        let c = Rgb::new(0.1, 0.2, 0.3);
        let arr: [Real; 3] = c.into();
        assert_eq!(Rgb::from(arr), c);
        let v: Vec3 = c.into();
        assert_eq!(Rgb::from(v), c);
    }

    #[test]
    fn saturate_clamps_and_keeps_nan() {
        assert_eq!(Rgb::new(-1.0, 0.25, 9.0).saturate(), Rgb::new(0.0, 0.25, 1.0));
        assert!(Rgb::new(Real::NAN, 0.0, 0.0).saturate().r.is_nan());
        assert_eq!(Rgb::BLACK + Rgb::WHITE, Rgb::WHITE);
    }
}
