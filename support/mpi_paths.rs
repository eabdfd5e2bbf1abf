// Included by the build scripts of the plugins that link MPI
// (liggghts-plugin/build.rs, lammps-plugin/build.rs).

/// OpenMPI include and library directories: `mpicxx --showme`, else the
/// Debian default locations.
fn mpi_paths() -> (Vec<PathBuf>, Vec<PathBuf>) {
    if let Ok(dir) = env::var("DEMCONTACT_MPI_INCLUDE") {
        return (vec![PathBuf::from(dir)], vec![]);
    }
    let showme = |what: &str, flag: &str| -> Vec<PathBuf> {
        Command::new("mpicxx")
            .arg(format!("--showme:{what}"))
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| {
                String::from_utf8_lossy(&o.stdout)
                    .split_whitespace()
                    .filter_map(|t| t.strip_prefix(flag).map(PathBuf::from))
                    .collect()
            })
            .unwrap_or_default()
    };
    let mut inc = showme("compile", "-I");
    let mut lib = showme("link", "-L");
    if inc.is_empty() {
        inc.push("/usr/lib/x86_64-linux-gnu/openmpi/include".into());
    }
    if lib.is_empty() {
        lib.push("/usr/lib/x86_64-linux-gnu/openmpi/lib".into());
    }
    (inc, lib)
}
