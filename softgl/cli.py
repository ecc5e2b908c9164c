"""The ``softgl`` command line: ``softgl demo`` writes the course gallery, ``softgl bench`` times it."""
import argparse
import sys
from pathlib import Path


def _demo(args):
    from .gallery import write_gallery
    out = Path(args.out)

    def progress(i, n, name):
        print(f"[{i}/{n}] {name}", file=sys.stderr)
    written = write_gallery(out, progress=None if args.quiet else progress)
    print(f"wrote {len(written) - 1} figures and {out / 'index.html'}")
    return 0


def _bench(args):
    from .bench import main as bench_main
    return bench_main(args)


def main(argv=None):
    p = argparse.ArgumentParser(prog="softgl", description="softgl: OpenGL 1.x on the CPU, no GPU needed.")
    sub = p.add_subparsers(dest="command", required=True)
    d = sub.add_parser("demo", help="render the course gallery (PNG files and index.html)")
    d.add_argument("--out", default="softgl-gallery", help="output folder (default: ./softgl-gallery)")
    d.add_argument("--quiet", action="store_true", help="no progress lines")
    d.set_defaults(run=_demo)
    b = sub.add_parser("bench", help="time the benchmark scenes on softgl and, if available, Mesa llvmpipe")
    b.add_argument("--frames", type=int, default=4, help="frames per scene; steady = fastest after the first")
    b.add_argument("--json", default=None, help="also write the results as JSON to this file")
    b.add_argument("--no-mesa", action="store_true", help="skip the Mesa reference")
    b.add_argument("--scene", action="append", default=None, help="only this scene: a built-in name or a GL program file (repeatable)")
    b.add_argument("--scene-file", action="append", default=None,
                   help="also this GL program file with WIDTH, HEIGHT and draw(gl), e.g. the shared bench scenes")
    b.add_argument("--scaling", action="store_true",
                   help="also the scaling scenes: 4M triangles, and 1M triangles at 3840x2160")
    b.add_argument("--threads", type=int, default=None, help="threads for softgl and llvmpipe (default: all cores)")
    b.add_argument("--quiet", action="store_true", help="no progress lines")
    b.set_defaults(run=_bench)
    args = p.parse_args(argv)
    try:
        return args.run(args)
    except (OSError, ValueError) as e:
        print(f"softgl {args.command}: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
