//! The stored time series' column names. OpenRocket writes each column under its display name
//! in the user's language (OpenRocket reference §4.4); hpr knows English and Portuguese as OpenRocket
//! 24.12 writes it (the one non-English file of the corpus, `AirumãProgReport2.ork`).

use super::document::DataBranch;

/// English name, then the Portuguese one, of each column hpr reads.
const TRANSLATIONS: [(&str, &str); 11] = [
    ("Time", "Tempo"),
    ("Altitude", "Altitude"),
    ("Thrust", "Impulso"),
    ("Mass", "Massa."),
    ("Propellant mass", "Massa do propelente"),
    ("Total velocity", "Velocidade total"),
    ("Drag coefficient", "Coeficiente de arrasto"),
    ("Mach number", "Número de Mach"),
    ("CG location", "Localização do CG"),
    ("CP location", "Localização do CP"),
    ("Stability margin calibers", "Calibres da margem de estabilidade"),
];

impl DataBranch {
    /// The index of the column OpenRocket names `english` in English, in whichever of the
    /// languages hpr knows the branch has it.
    pub fn stored_column(&self, english: &str) -> Option<usize> {
        self.column_index(english).or_else(|| {
            let (_, portuguese) = TRANSLATIONS.iter().find(|(name, _)| *name == english)?;
            self.column_index(portuguese)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn branch(columns: &[&str]) -> DataBranch {
        DataBranch { columns: columns.iter().map(|c| c.to_string()).collect(), ..Default::default() }
    }

    #[test]
    fn a_column_is_found_in_english_or_portuguese() {
        assert_eq!(branch(&["Time", "Mass"]).stored_column("Mass"), Some(1));
        assert_eq!(branch(&["Tempo", "Impulso", "Massa."]).stored_column("Mass"), Some(2));
        assert_eq!(branch(&["Tempo", "Impulso"]).stored_column("Thrust"), Some(1));
        assert_eq!(branch(&["Tempo", "Massa do propelente"]).stored_column("Propellant mass"), Some(1));
        assert_eq!(branch(&["Tempo"]).stored_column("CG location"), None);
        assert_eq!(branch(&["Motor mass"]).stored_column("Motor mass"), Some(0));
    }
}
