//! `steadfast`: thin command-line front end of the steadfast library.

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use steadfast::FrictionModel;
use steadfast_cli::output::{self, Format};
use steadfast_cli::{
    analyze, bench, check, parse_model, percentage, plan, plot, region, report, schema, simulate,
    studio, view, Failure,
};

/// Does a modular robot stay put on the ground, and how sure is that?
#[derive(Parser)]
#[command(name = "steadfast", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Stability of a static scenario: the loads, potential stability (the
    /// verdict with its evidence), the robustness margin, μ_min, percentage
    /// stability (PS, %) and guaranteed stability.
    ///
    /// Potential stability: some contact forces inside the friction model
    /// balance the load (eqs. 4.4-4.6); percentage stability: the share of
    /// the normal-force distributions balancing the load under which
    /// friction holds the body (eq. 4.23); guaranteed: it holds under all
    /// of them. --bounds adds the verdicts under the inscribed pyramid, the
    /// cone and the outer pyramid.
    Check {
        /// Scenario file (.toml, or .json; - reads standard input).
        file: String,
        /// Friction model overriding the scenario's: pyramid:N, outer:N, cone.
        #[arg(long, value_parser = parse_model)]
        friction: Option<FrictionModel>,
        /// Also report the inscribed pyramid, the cone and the outer pyramid.
        #[arg(long)]
        bounds: bool,
        #[command(flatten)]
        percentage: percentage::PercentageArgs,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// μ_min: the smallest friction coefficient that keeps the body still
    /// (potentially stable), or `never` when no friction does.
    MuMin {
        /// Scenario file (.toml, or .json; - reads standard input).
        file: String,
        /// Friction model overriding the scenario's.
        #[arg(long, value_parser = parse_model)]
        friction: Option<FrictionModel>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Where the centre of mass may go: the equilibrium region, the CoM
    /// positions across gravity (mass, height and the other loads as given)
    /// at which the body is potentially stable, a convex polygon computed
    /// exactly, each vertex with re-checked contact forces and each edge
    /// with a re-checked certificate that the CoM just beyond it is not.
    Region {
        /// Scenario file (.toml, or .json; - reads standard input): static
        /// with `loads` (mass and centre of mass), or a motion with --at.
        file: String,
        /// Friction model overriding the scenario's: pyramid:N or outer:N.
        #[arg(long, value_parser = parse_model)]
        friction: Option<FrictionModel>,
        /// What to compute, comma separated: equilibrium (always), guaranteed
        /// (PS = 100 %, §4.3), ps (the PS map, eq. 4.23), robust (margin ≥
        /// ε, with --margin).
        #[arg(long, value_enum, value_delimiter = ',', default_value = "equilibrium")]
        what: Vec<region::What>,
        /// The PS map's grid: N × N CoM positions over the region's bounding
        /// box (implies --what ps; default 40 with --what ps).
        #[arg(long, value_name = "N", visible_alias = "ps-map")]
        grid: Option<usize>,
        /// Rays bracketing the guaranteed region where its exact pieces are
        /// beyond their work bound.
        #[arg(long, value_name = "N", default_value_t = 32)]
        rays: usize,
        /// The robust region: CoMs whose robustness margin (per unit
        /// ‖F_R‖, as `check` prints it) is at least ε (implies --what
        /// robust).
        #[arg(long, value_name = "ε", allow_negative_numbers = true)]
        margin: Option<f64>,
        /// A motion scenario (I-Cubes or URDF) at time T, s: its mass,
        /// centre of mass and inertial force and moment at T, held while
        /// the CoM moves.
        #[arg(long, value_name = "T", allow_negative_numbers = true)]
        at: Option<f64>,
        /// The equilibrium region at these CoM heights as well (m, along
        /// −g, comma separated; at most 64): it depends on the height only
        /// when a load moves with the CoM (`loads.com_acceleration`).
        #[arg(
            long,
            value_name = "H",
            value_delimiter = ',',
            allow_negative_numbers = true
        )]
        heights: Vec<f64>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = region::RegionFormat::Table)]
        format: region::RegionFormat,
        /// Output file; standard output if omitted.
        #[arg(short, long)]
        out: Option<String>,
    },
    /// Linearisation efficiency η(N) of the inscribed and the outer
    /// (circumscribed) pyramids (Fig. 4.6).
    Efficiency {
        /// Numbers of faces, comma separated.
        #[arg(long, value_delimiter = ',', default_value = "4,6,8,10,12")]
        faces: Vec<usize>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Stability of a motion: at every instant the ground reaction,
    /// potential, percentage and guaranteed stability and its class
    /// (unstable, partial, guaranteed); the intervals of each class with
    /// their boundaries refined, and whether the motion is executable.
    Analyze(analyze::AnalyzeArgs),
    /// A reconfiguration plan whose every move is certified executable: the
    /// moves, each rotation's stability, the totals, the proved lower bound
    /// on rotations and the search figures (or why no plan exists).
    Plan(plan::PlanArgs),
    /// In-process timings (medians): the potential check on the standard
    /// instance, or another suite.
    Bench(bench::BenchArgs),
    /// SVG figures (standard output unless -o).
    #[command(subcommand)]
    Plot(PlotCommand),
    /// A self-contained 3-D viewer page (HTML, works offline): the robot
    /// along its motion coloured by stability class, or a static body with
    /// its contacts, friction pyramids and evidence.
    View {
        /// Scenario file (.toml, or .json; - reads standard input), motion
        /// (I-Cubes or URDF) or static.
        file: String,
        /// Output file.
        #[arg(short, long, default_value = "view.html")]
        out: String,
        /// Step size h, s, overriding a motion scenario's discretisation.
        #[arg(long, allow_negative_numbers = true)]
        step: Option<f64>,
        /// Friction model overriding the scenario's: pyramid:N, outer:N, cone.
        #[arg(long, value_parser = parse_model)]
        friction: Option<FrictionModel>,
    },
    /// A self-contained HTML report: DIR/report.html and DIR/result.json
    /// (static scenario: the output of `check --bounds --format json`;
    /// motion scenario, one with `[robot]`: that of `analyze --format json`).
    Report {
        /// Scenario file (.toml, or .json; - reads standard input).
        file: String,
        /// Output directory (created if missing).
        #[arg(short, long)]
        out: String,
        /// Friction model overriding the scenario's.
        #[arg(long, value_parser = parse_model)]
        friction: Option<FrictionModel>,
    },
    /// The scenario in the rapier physics engine: displacement, rotation
    /// and tilt over time, and whether the body moved; with --agree, the
    /// analysis instant by instant against it (exit 3 on disagreement).
    #[cfg_attr(
        not(feature = "simulate"),
        command(
            about = "The scenario in the rapier physics engine (not in this build: see --help)",
            long_about = format!(
                "The scenario in the rapier physics engine: displacement, rotation and \
                 tilt over time, and whether the body moved; with --agree, the analysis \
                 instant by instant against it (exit 3 on disagreement).\n\n\
                 This build has no simulate command (rapier is left out to keep the \
                 build short); rebuild with `{}`.",
                simulate::REBUILD
            )
        )
    )]
    Simulate(simulate::SimulateArgs),
    /// One self-contained HTML page, the studio: the engine compiled to
    /// WebAssembly, to build a static scene (contacts, μ, friction model,
    /// mass, centre of mass, external loads) and see its stability live.
    #[cfg_attr(
        not(feature = "studio"),
        command(
            about = "The studio: build a static scene and see its stability live (not in this build: see --help)",
            long_about = format!(
                "One self-contained HTML page, the studio: the engine compiled to \
                 WebAssembly, to build a static scene and see its stability live.\n\n\
                 This build has no studio command (the WebAssembly build is left out \
                 to keep the build short); rebuild with `{}`.",
                studio::REBUILD
            )
        )
    )]
    Studio {
        /// Static scenario to start from (.toml, or .json; - reads standard
        /// input); without it, a box on 4 contacts.
        file: Option<String>,
        /// Output file.
        #[arg(short, long, default_value = "studio.html")]
        out: String,
    },
    /// JSON Schemas of every JSON output and of the scenario formats (the
    /// files of docs/schema/): without arguments, their names.
    Schema {
        /// Which schema (e.g. check, analyze, scenario-static); every one
        /// with -o.
        name: Option<String>,
        /// Write NAME.schema.json into this directory instead of printing.
        #[arg(short, long, value_name = "DIR")]
        out: Option<String>,
    },
}

#[derive(Subcommand)]
enum PlotCommand {
    /// η vs number of faces, inscribed and outer pyramids (Fig. 4.6).
    Efficiency {
        /// Output file (.svg); standard output if omitted.
        #[arg(short, long)]
        out: Option<String>,
        /// Numbers of faces, comma separated (even, ≥ 4).
        #[arg(long, value_delimiter = ',', default_value = plot::DEFAULT_FACES)]
        faces: Vec<usize>,
    },
    /// μ_min vs number of faces of a scenario, the cone as a line (Fig. 4.11).
    MuMin {
        /// Scenario file (.toml, or .json; - reads standard input).
        file: String,
        /// Output file (.svg); standard output if omitted.
        #[arg(short, long)]
        out: Option<String>,
        /// Numbers of faces, comma separated (even, ≥ 4).
        #[arg(long, value_delimiter = ',', default_value = plot::DEFAULT_FACES)]
        faces: Vec<usize>,
    },
    /// V_N, S and the thesis' grid points of a static scenario with
    /// n_z = n_c − 3 ∈ {1, 2} contacts on one plane (Fig. 6.3).
    Region {
        /// Scenario file (.toml, or .json; - reads standard input).
        file: String,
        /// Output file (.svg); standard output if omitted.
        #[arg(short, long)]
        out: Option<String>,
        /// Friction model overriding the scenario's: pyramid:N, outer:N, cone.
        #[arg(long, value_parser = parse_model)]
        friction: Option<FrictionModel>,
        #[command(flatten)]
        percentage: percentage::PercentageArgs,
    },
    /// PS(t) over the shaded unstable / partial / guaranteed intervals and
    /// the ground reaction over time, of a motion scenario.
    Motion {
        /// Motion scenario file (.toml, or .json; - reads standard input).
        file: String,
        /// Output file (.svg); standard output if omitted.
        #[arg(short, long)]
        out: Option<String>,
        /// Step size h, s, overriding the scenario's discretisation.
        #[arg(long, allow_negative_numbers = true)]
        step: Option<f64>,
        /// Friction model overriding the scenario's: pyramid:N, outer:N, cone.
        #[arg(long, value_parser = parse_model)]
        friction: Option<FrictionModel>,
        /// Potential stability only (no PS line, unstable/partial shading).
        #[arg(long)]
        potential_only: bool,
    },
    /// Potential-check time vs number of contacts, measured now (Fig. 4.8).
    Timing {
        /// Output file (.svg); standard output if omitted.
        #[arg(short, long)]
        out: Option<String>,
        /// Numbers of contacts n_c, comma separated (4 ≤ n_c ≤ 1024).
        #[arg(long, value_delimiter = ',', default_value = "4,16,64,256")]
        contacts: Vec<usize>,
        /// Friction models, comma separated.
        #[arg(long, value_delimiter = ',', value_parser = parse_model,
              default_value = "pyramid:4,pyramid:8,outer:8,cone")]
        friction: Vec<FrictionModel>,
    },
}

/// The arguments, or the exit code of `--help`, `--version` or a usage
/// error. clap's own exit ignores a failing standard output, so help is
/// printed here: `--help > /dev/full` exits 1 with a message, a closed pipe
/// (`--help | head`) ends quietly.
fn parse_args() -> Result<Cli, ExitCode> {
    let e = match Cli::try_parse() {
        Ok(cli) => return Ok(cli),
        Err(e) => e,
    };
    if e.use_stderr() {
        // A usage error (exit 2); a failing stderr cannot be reported.
        let _ = e.print();
        return Err(ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2)));
    }
    let printed = e.print().and_then(|()| std::io::stdout().flush());
    match printed {
        Err(err) if err.kind() != std::io::ErrorKind::BrokenPipe => {
            let _ = writeln!(
                std::io::stderr(),
                "error: standard output: cannot write: {err}"
            );
            Err(ExitCode::from(1))
        }
        _ => Err(ExitCode::SUCCESS),
    }
}

fn main() -> ExitCode {
    let cli = match parse_args() {
        Ok(cli) => cli,
        Err(code) => return code,
    };
    let result = match cli.command {
        Command::Check {
            file,
            friction,
            bounds,
            percentage,
            format,
        } => check::check(&file, friction, bounds, &percentage, format),
        Command::MuMin {
            file,
            friction,
            format,
        } => check::mu_min(&file, friction, format),
        Command::Efficiency { faces, format } => check::efficiency(&faces, format),
        Command::Region {
            file,
            friction,
            what,
            grid,
            rays,
            margin,
            at,
            heights,
            format,
            out,
        } => region::run(
            &file,
            &region::RegionRequest {
                friction,
                what: &what,
                grid,
                rays,
                margin,
                at,
                heights: &heights,
                format,
            },
            out.as_deref(),
        ),
        // Per instant, so streamed: written as rendered, never whole.
        Command::Analyze(args) => analyze::run(&args).and_then(|m| {
            output::stream_stdout(|w| analyze::write(&m, &args, w)).map(|()| String::new())
        }),
        Command::Plan(args) => plan::run(&args),
        Command::Bench(args) => bench::run(&args),
        Command::Plot(PlotCommand::Efficiency { out, faces }) => {
            plot::efficiency(&faces, out.as_deref())
        }
        Command::Plot(PlotCommand::MuMin { file, out, faces }) => {
            plot::mu_min(&file, &faces, out.as_deref())
        }
        Command::Plot(PlotCommand::Region {
            file,
            out,
            friction,
            percentage,
        }) => plot::region_command(&file, friction, &percentage, out.as_deref()),
        Command::Plot(PlotCommand::Motion {
            file,
            out,
            step,
            friction,
            potential_only,
        }) => {
            let args = percentage::PercentageArgs::default();
            let req = analyze::MotionRequest {
                step,
                friction,
                potential_only,
                ..analyze::MotionRequest::defaults(&args)
            };
            plot::motion(&file, &req, out.as_deref())
        }
        Command::Plot(PlotCommand::Timing {
            out,
            contacts,
            friction,
        }) => plot::timing(&contacts, &friction, out.as_deref()),
        Command::Report {
            file,
            out,
            friction,
        } => report::report(&file, friction, &out),
        Command::View {
            file,
            out,
            step,
            friction,
        } => view::view(&file, Some(&out), step, friction),
        Command::Simulate(args) => return simulate::main(&args),
        Command::Studio { file, out } => studio::studio(file.as_deref(), &out),
        Command::Schema { name, out } => schema::run(name.as_deref(), out.as_deref()),
    };
    // A failing stderr cannot be reported anywhere; the exit code still is.
    let report = |msg: String| {
        let _ = writeln!(std::io::stderr(), "{}", output::printable_message(&msg));
    };
    match result {
        Ok(text) => match output::write_stdout(&text) {
            Ok(()) => ExitCode::SUCCESS,
            Err(Failure::Io(msg)) => {
                report(format!("error: {msg}"));
                ExitCode::from(1)
            }
            Err(_) => ExitCode::from(1),
        },
        Err(Failure::Input(msg)) => {
            report(format!("error: {msg}"));
            ExitCode::from(2)
        }
        Err(Failure::Internal(msg)) => {
            report(format!("internal error: {msg}"));
            ExitCode::from(1)
        }
        Err(Failure::Io(msg)) => {
            report(format!("error: {msg}"));
            ExitCode::from(1)
        }
    }
}
