//! F.7: the numerical solutions of the spherical equations (F.5.7).

use crate::Figure;

/// The F.7 figures, in book order.
pub fn all() -> Result<Vec<Figure>, dumbbell::Error> {
    Ok(vec![])
}
