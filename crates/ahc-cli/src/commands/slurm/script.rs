//! The batch scripts of `ahc slurm`: a job array whose task K runs shard K/N into
//! `DIR/shard-K`, a merge job that joins them into `DIR/merged`, and `submit.sh`, which submits
//! the merge with `--dependency=afterok:<array job>`. Every path in them is absolute.

use std::path::{Path, PathBuf};

/// One sweep spread over `shards` array tasks.
pub struct Job {
    /// The `ahc` binary the jobs run (this one).
    pub exe: PathBuf,
    /// `optimize` or `operability`.
    pub sweep: String,
    /// The sweep's flags, passed to every shard.
    pub args: Vec<String>,
    pub shards: u32,
    /// Absolute.
    pub dir: PathBuf,
    pub partition: Option<String>,
    pub time: Option<String>,
    pub cpus_per_task: u32,
}

pub const ARRAY: &str = "array.sbatch";
pub const MERGE: &str = "merge.sbatch";
pub const SUBMIT: &str = "submit.sh";
pub const LOGS: &str = "logs";
pub const MERGED: &str = "merged";

/// `s` as one shell word.
pub fn quote(s: &str) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c);
    if !s.is_empty() && s.chars().all(plain) {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

fn path(p: &Path) -> String {
    quote(&p.display().to_string())
}

impl Job {
    fn header(&self, name: &str, log: &str) -> String {
        let mut h = format!(
            "#!/bin/bash\n#SBATCH --job-name={name}\n#SBATCH --output={}\n",
            self.dir.join(LOGS).join(log).display()
        );
        if let Some(p) = &self.partition {
            h.push_str(&format!("#SBATCH --partition={p}\n"));
        }
        h
    }

    /// The job array: task K runs shard K/N.
    pub fn array(&self) -> String {
        let mut s = self.header(&format!("ahc-{}", self.sweep), "shard-%a.log");
        s.push_str(&format!(
            "#SBATCH --array=1-{}\n#SBATCH --cpus-per-task={}\n",
            self.shards, self.cpus_per_task
        ));
        if let Some(t) = &self.time {
            s.push_str(&format!("#SBATCH --time={t}\n"));
        }
        let args: Vec<String> = self.args.iter().map(|a| quote(a)).collect();
        s.push_str(&format!(
            "# Written by `ahc slurm {sweep}`: array task K runs shard K/{n} into shard-K.\n\
             set -euo pipefail\n\
             export RAYON_NUM_THREADS=\"${{SLURM_CPUS_PER_TASK:-{cpus}}}\"\n\
             exec {exe} {sweep} {args}{sep}--shard \"${{SLURM_ARRAY_TASK_ID}}/{n}\" \\\n    \
             --out {dir}/shard-\"${{SLURM_ARRAY_TASK_ID}}\"\n",
            sweep = self.sweep,
            n = self.shards,
            cpus = self.cpus_per_task,
            exe = path(&self.exe),
            args = args.join(" "),
            sep = if args.is_empty() { "" } else { " " },
            dir = path(&self.dir),
        ));
        s
    }

    /// The merge of every shard into `DIR/merged`.
    pub fn merge(&self) -> String {
        let mut s = self.header(&format!("ahc-{}-merge", self.sweep), "merge.log");
        s.push_str(&format!(
            "# Written by `ahc slurm {sweep}`: joins shard-1 … shard-{n} into {merged} once the \
             array has finished (submit.sh).\n\
             set -euo pipefail\n\
             exec {exe} merge {dir}/shard-{{1..{n}}} --out {dir}/{merged}\n",
            sweep = self.sweep,
            n = self.shards,
            exe = path(&self.exe),
            dir = path(&self.dir),
            merged = MERGED,
        ));
        s
    }

    /// Submits the array, then the merge with `afterok` on it; prints both job ids.
    pub fn submit(&self) -> String {
        format!(
            "#!/bin/sh\n\
             # Written by `ahc slurm {sweep}`: the array, then the merge once every task ended well.\n\
             set -eu\n\
             array=$(sbatch --parsable {array})\n\
             array=${{array%%;*}}\n\
             merge=$(sbatch --parsable --dependency=afterok:\"$array\" {merge})\n\
             echo \"array job $array ({n} shards), merge job ${{merge%%;*}}: {merged}\"\n",
            sweep = self.sweep,
            n = self.shards,
            array = path(&self.dir.join(ARRAY)),
            merge = path(&self.dir.join(MERGE)),
            merged = self.dir.join(MERGED).display(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_are_quoted_for_the_shell() {
        assert_eq!(quote("heave.amplitude_m=2"), "heave.amplitude_m=2");
        assert_eq!(quote("sea.kind=\"jonswap\""), "'sea.kind=\"jonswap\"'");
        assert_eq!(quote("it's"), r"'it'\''s'");
        assert_eq!(quote(""), "''");
    }

    #[test]
    fn the_array_picks_its_shard_from_the_task_id() {
        let job = Job {
            exe: "/opt/ahc".into(),
            sweep: "optimize".into(),
            args: vec!["--sheaves".into(), "3,5,7".into()],
            shards: 3,
            dir: "/runs/x".into(),
            partition: Some("short".into()),
            time: Some("30".into()),
            cpus_per_task: 2,
        };
        let a = job.array();
        for line in [
            "#SBATCH --array=1-3",
            "#SBATCH --partition=short",
            "#SBATCH --time=30",
            "#SBATCH --output=/runs/x/logs/shard-%a.log",
            "exec /opt/ahc optimize --sheaves 3,5,7 --shard \"${SLURM_ARRAY_TASK_ID}/3\"",
        ] {
            assert!(a.contains(line), "{line} not in\n{a}");
        }
        assert!(
            job.merge()
                .contains("exec /opt/ahc merge /runs/x/shard-{1..3} --out /runs/x/merged")
        );
        assert!(
            job.submit()
                .contains("--dependency=afterok:\"$array\" /runs/x/merge.sbatch")
        );
    }
}
