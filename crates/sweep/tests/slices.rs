//! Grid slices: the shards of any count partition the grid, and the concatenated slices are
//! bitwise the whole grid's run.

use wheelrail_lubrication::DampingModel;
use wheelrail_sweep::{
    GridSpec, Scenario, Silent, grid_points, run_grid, run_grid_slice, shard_range,
};

#[test]
fn shards_partition_every_grid() {
    for total in [0usize, 1, 2, 5, 24, 97] {
        for count in 1..=7 {
            let mut next = 0;
            for i in 0..count {
                let r = shard_range(total, i, count).expect("a shard below the count");
                assert_eq!(r.start, next, "total {total}, shard {i}/{count}");
                assert!(r.end >= r.start);
                next = r.end;
            }
            assert_eq!(next, total, "the shards of {count} cover {total}");
        }
    }
    assert_eq!(shard_range(10, 3, 3), None);
    assert_eq!(shard_range(10, 0, 0), None);
    assert_eq!(
        shard_range(usize::MAX, 1, 2).map(|r| r.start),
        Some(usize::MAX / 2)
    );
}

#[test]
fn concatenated_slices_equal_the_whole_grid() {
    let mut s = Scenario::default();
    s.characteristic.damping = DampingModel::SolidOnly;
    s.dynamics.points = 7;
    s.dynamics.backbone_points = 3;
    s.grid = GridSpec {
        sigma_um: Some(vec![0.3, 0.4]),
        excitation_ratio: Some(vec![0.5, 1.0, 2.0]),
        ..Default::default()
    };
    let total = grid_points(&s).unwrap();
    assert_eq!(total, 6);
    let whole = run_grid(&s, &Silent).unwrap();
    let mut joined = Vec::new();
    for i in 0..4 {
        let r = shard_range(total, i, 4).unwrap();
        joined.extend(run_grid_slice(&s, r, &Silent).unwrap());
    }
    assert_eq!(joined.len(), whole.len());
    for (a, b) in joined.iter().zip(&whole) {
        let (a, b) = (a.as_ref().unwrap(), b.as_ref().unwrap());
        // bitwise: the serialised results are the same text
        assert_eq!(
            serde_json::to_string(a).unwrap(),
            serde_json::to_string(b).unwrap()
        );
    }
    // a range past the end is cut to the grid
    assert_eq!(run_grid_slice(&s, 5..99, &Silent).unwrap().len(), 1);
    assert!(run_grid_slice(&s, 9..12, &Silent).unwrap().is_empty());
}
