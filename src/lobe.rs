//! The choice of specular lobe, shared by the f32 API and its f64 twin.

/// Which specular lobe a [`Material`](crate::Material) uses.
///
/// Both are in [`reflection`](crate::reflection); see there for the formulas.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Lobe {
    /// Phong (1975): `max(R·V, 0)^n`, with `R` the mirror of `L` about `N`.
    Phong,
    /// Blinn (1977): `max(N·H, 0)^n`, with `H` the half vector of `L` and `V`.
    ///
    /// The form written in the course notes this crate follows, and what OpenGL's fixed function computes;
    /// the default.
    #[default]
    BlinnPhong,
}
