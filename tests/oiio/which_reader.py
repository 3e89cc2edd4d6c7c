# SPDX-License-Identifier: Apache-2.0
"""Which reader OpenImageIO's Python module gets for each file, in one process.

    python which_reader.py [--import-first | --import-late] FILE...

Prints one line per file: the format name ImageInput.open gives, a space, the one ImageBuf
reports (or "error" for either). --import-first imports radiance_oiio before anything else, as
users are told to; --import-late opens the last file through ImageInput first, then imports it.
The module's warnings are printed as "warning: ..." lines first.
"""
import sys
import warnings

args = sys.argv[1:]
mode = args.pop(0) if args and args[0].startswith("--import") else None
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    if mode == "--import-first":
        import radiance_oiio  # noqa: F401
    import OpenImageIO as oiio
    if mode == "--import-late":
        oiio.ImageInput.open(args[-1])
        import radiance_oiio  # noqa: F401,F811
for w in caught:
    print("warning: %s: %s" % (w.category.__name__, w.message))
for path in args:
    inp = oiio.ImageInput.open(path)
    first = inp.format_name() if inp else "error"
    if inp:
        inp.close()
    # The header only: OIIO 3.0.21's own Softimage reader crashes reading the pixels of its
    # bomb-40000.pic, with or without this plugin.
    # (init_spec returns None in OIIO 2.4's module: ask has_error instead.)
    buf = oiio.ImageBuf()
    buf.init_spec(path, 0, 0)
    second = "error" if buf.has_error else buf.file_format_name
    buf.geterror()
    print(first, second)
