//! The nearest valid name to a misspelt one, for messages ("did you mean").

/// The candidate nearest `word` by edit distance, if within half its length.
pub fn nearest<'a, S: AsRef<str>>(word: &str, candidates: &'a [S]) -> Option<&'a str> {
    candidates
        .iter()
        .map(|c| (edit_distance(word, c.as_ref()), c.as_ref()))
        .min_by_key(|(d, _)| *d)
        .filter(|(d, _)| *d <= word.chars().count().div_ceil(2).max(1))
        .map(|(_, c)| c)
}

/// Levenshtein distance over chars.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let substitution = diagonal + usize::from(ca != cb);
            diagonal = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(row[j + 1] + 1);
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_name_is_the_one_a_typo_came_from() {
        let names = ["clearance_m", "stiffness_n_per_m", "friction_coefficient"];
        assert_eq!(nearest("clearence_m", &names), Some("clearance_m"));
        assert_eq!(nearest("zzzzzzzzzzzzzzzzzzzzzz", &names), None);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(
            nearest(
                "finite_element",
                &["lateral-torsional", "lateral", "finite-element"]
            ),
            Some("finite-element")
        );
    }
}
