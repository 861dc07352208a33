//! The plots' point labels: where `place_labels` puts them, against boxes
//! worked out by hand, and that a crowd of them never touches.

use agaa_bench::report::plot::{LABEL_GAP, Rect, place_labels};

const BOUNDS: Rect = Rect { x0: 0, y0: 0, x1: 400, y1: 300 };

#[test]
fn a_label_in_free_space_goes_right_of_its_point() {
    // The first candidate: 6 px right, centred on the point's row (7 / 2 = 3).
    let placed = place_labels(&[(100, 100)], &[(20, 7)], &[], &[], BOUNDS);
    assert_eq!(placed, [Some(Rect { x0: 106, y0: 97, x1: 126, y1: 104 })]);
}

#[test]
fn a_label_moves_off_what_is_taken_and_off_points() {
    // The right is taken: it goes left, 6 px before the point.
    let taken = [Rect::at(104, 90, 60, 20)];
    let placed = place_labels(&[(100, 100)], &[(20, 7)], &taken, &[], BOUNDS);
    assert_eq!(placed, [Some(Rect::at(74, 97, 20, 7))]);
    // A point to the right and one to the left: it goes above.
    let dots = [Rect::at(110, 96, 9, 9), Rect::at(80, 96, 9, 9)];
    let placed = place_labels(&[(100, 100)], &[(20, 7)], &[], &dots, BOUNDS);
    assert_eq!(placed, [Some(Rect::at(90, 87, 20, 7))]);
}

#[test]
fn a_label_that_fits_nowhere_is_left_out() {
    let placed = place_labels(&[(5, 5)], &[(20, 7)], &[], &[], Rect::at(0, 0, 10, 10));
    assert_eq!(placed, [None]);
}

#[test]
fn a_crowd_of_labels_never_touches() {
    // 40 labels of three widths on a few pixels, as the report's modes
    // crowd at one shading time; one taken box beside them.
    let at: Vec<(i32, i32)> = (0..40).map(|i| (150 + i % 5, 120 + i % 3)).collect();
    let sizes: Vec<(i32, i32)> = (0..40).map(|i| (12 + 6 * (i % 3), 7)).collect();
    let taken = [Rect::at(140, 100, 30, 10)];
    let placed = place_labels(&at, &sizes, &taken, &[], BOUNDS);
    let boxes: Vec<Rect> = placed.iter().flatten().copied().collect();
    assert!(boxes.len() >= 20, "only {} of 40 placed", boxes.len());
    for (i, a) in boxes.iter().enumerate() {
        assert!(a.x0 >= 0 && a.y0 >= 0 && a.x1 <= 400 && a.y1 <= 300, "{a:?} outside");
        assert!(!a.touches(&taken[0]), "{a:?} on the taken box");
        for b in &boxes[i + 1..] {
            // Apart by more than the gap on one axis at least.
            let apart = a.x1 + LABEL_GAP <= b.x0
                || b.x1 + LABEL_GAP <= a.x0
                || a.y1 + LABEL_GAP <= b.y0
                || b.y1 + LABEL_GAP <= a.y0;
            assert!(apart, "{a:?} and {b:?} touch");
        }
    }
}
