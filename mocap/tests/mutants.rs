//! Seeded mutation test: hundreds of mutants of the c3d.org sample trial
//! and of tests/data/arm-at-rest.csv (header words set to 0, 1, 32767,
//! 65535 or at random, random bytes in the header, the parameter section
//! and the data, truncation at random lengths), each read or refused with
//! a clear one-line error, under a memory limit measured by a counting
//! allocator: the peak allocated while reading one mutant stays below
//! 2 MiB (the sample is 753 KB; what it needs of it here is well under
//! that). The memory bombs of cli/tests/hostile.rs asked for gigabytes.

use rotseq_mocap::markers::{MarkerError, load_bytes};
use std::alloc::{GlobalAlloc, Layout, System};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Counts live bytes and their peak.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

/// SplitMix64: a fixed seed gives the same mutants on every run.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

const LIMIT: usize = 2 << 20;

fn data(name: &str) -> Vec<u8> {
    std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../tests/data")
            .join(name),
    )
    .unwrap()
}

/// Reads one mutant; returns whether it was read (fully or truncated).
fn check(name: &str, bytes: &[u8], wanted: &[String], what: &str) -> bool {
    let before = LIVE.load(Ordering::Relaxed);
    PEAK.store(before, Ordering::Relaxed);
    let result = load_bytes(Path::new(name), bytes, wanted, Some(100.0));
    let peak = PEAK.load(Ordering::Relaxed) - before;
    assert!(peak < LIMIT, "{what}: {peak} bytes allocated at the peak");
    match result {
        Ok(t) => {
            for p in &t.points {
                assert_eq!(p.len(), t.frames.len(), "{what}");
                assert!(
                    p.iter().flatten().all(|v| v.iter().all(|x| x.is_finite())),
                    "{what}"
                );
            }
            true
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(
                !msg.is_empty() && msg.chars().count() <= 400,
                "{what}: {} chars: {msg}",
                msg.chars().count()
            );
            assert!(!msg.chars().any(char::is_control), "{what}: {msg:?}");
            assert!(!msg.contains("Error("), "{what}: a debug dump: {msg}");
            matches!(
                e,
                MarkerError::Truncated { .. } | MarkerError::CsvCut { .. }
            )
        }
    }
}

#[test]
fn mutants_are_read_or_refused_within_the_memory_limit() {
    let sample = data("c3d-org-sample03/gait-pig-nz.c3d");
    let csv = data("arm-at-rest.csv");
    let c3d_wanted: Vec<String> = ["RFEO", "RFEA", "RFEL", "RFEP", "PELO", "LASI"]
        .map(String::from)
        .to_vec();
    let csv_wanted: Vec<String> = ["THXO", "THXX", "HUMX", "HUMO"].map(String::from).to_vec();
    assert!(check("s.c3d", &sample, &c3d_wanted, "the sample itself"));
    let mut rng = Rng(16);
    let (mut read, mut refused) = (0, 0);
    for i in 0..400 {
        let mut m = sample.clone();
        let kind = i % 6;
        match kind {
            0 => {
                let at = rng.below(512);
                m[at] = rng.next() as u8;
            }
            1 => {
                let word = 1 + rng.below(12);
                let value: u16 = [0, 1, 0x7fff, 0xffff, rng.next() as u16][rng.below(5)];
                m[2 * word - 2..2 * word].copy_from_slice(&value.to_le_bytes());
            }
            2 => {
                for _ in 0..1 + rng.below(4) {
                    let at = 512 + rng.below(18944 - 512);
                    m[at] = rng.next() as u8;
                }
            }
            3 => m.truncate(rng.below(sample.len())),
            4 => {
                for _ in 0..1 + rng.below(64) {
                    let at = 18944 + rng.below(sample.len() - 18944);
                    m[at] = rng.next() as u8;
                }
            }
            _ => {
                let at = 512 + 2 * rng.below((18944 - 512) / 2);
                let value: u16 = [0x7fff, 0xffff, 0x8000][rng.below(3)];
                m[at..at + 2].copy_from_slice(&value.to_le_bytes());
            }
        }
        // Half by extension, half by content.
        let name = if i % 2 == 0 { "m.c3d" } else { "m" };
        if check(
            name,
            &m,
            &c3d_wanted,
            &format!("C3D mutant {i} (kind {kind})"),
        ) {
            read += 1;
        } else {
            refused += 1;
        }
    }
    for i in 0..100 {
        let mut m = csv.clone();
        match i % 3 {
            0 => {
                let at = rng.below(m.len());
                m[at] = rng.next() as u8;
            }
            1 => m.truncate(rng.below(csv.len())),
            _ => {
                let at = rng.below(m.len());
                let byte = [b',', b'\n', b'"', b'\r', 0][rng.below(5)];
                m.insert(at, byte);
            }
        }
        let name = if i % 2 == 0 { "m.csv" } else { "m" };
        if check(name, &m, &csv_wanted, &format!("CSV mutant {i}")) {
            read += 1;
        } else {
            refused += 1;
        }
    }
    // Both outcomes occur, so both paths were checked.
    assert!(read > 50 && refused > 50, "{read} read, {refused} refused");
}
