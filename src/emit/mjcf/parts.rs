//! What the drive-side writers (ROS transmissions, the tendon extension)
//! add to the document, and the two name spaces they share.

use super::names::NameSet;
use crate::emit::xml::El;

/// Elements for `<tendon>`, `<equality>` and `<actuator>`.
#[derive(Debug, Default)]
pub struct Parts {
    /// `<fixed>` tendons.
    pub tendons: Vec<El>,
    /// `<tendon>` equalities.
    pub equalities: Vec<El>,
    /// `<motor>` actuators.
    pub actuators: Vec<El>,
    /// Tendon names taken.
    pub tendon_names: NameSet,
    /// Actuator names taken.
    pub actuator_names: NameSet,
}

impl Parts {
    /// Adds a `<fixed>` tendon over `(joint, coef)` (zero coefficients
    /// left out) and returns the name it got.
    pub fn fixed(&mut self, want: &str, coefs: &[(&str, f64)]) -> String {
        let name = self.tendon_names.claim(want);
        let mut el = El::new("fixed").attr("name", &name);
        for (joint, coef) in coefs.iter().filter(|(_, c)| *c != 0.0) {
            el.push(
                El::new("joint")
                    .attr("joint", *joint)
                    .attr_num("coef", *coef),
            );
        }
        self.tendons.push(el);
        name
    }

    /// Adds a `<spatial>` tendon (`el`, its path) named `want` (made
    /// unique) and returns the name it got.
    pub fn spatial(&mut self, want: &str, el: &El) -> String {
        let name = self.tendon_names.claim(want);
        self.tendons.push(el.clone().with_first("name", &name));
        name
    }

    /// A `<motor>` named `want` (made unique) on `target` (`joint` or
    /// `tendon` = `name`), gear left out when 1; the caller adds ranges and
    /// pushes it to `actuators`.
    pub fn motor(&mut self, want: &str, target: (&'static str, &str), gear: f64) -> El {
        let name = self.actuator_names.claim(want);
        let mut el = El::new("motor").attr("name", name).attr(target.0, target.1);
        if gear != 1.0 {
            el.set_num("gear", gear);
        }
        el
    }
}
