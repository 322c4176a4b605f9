# The Python module against the tool: the same frames and metrics bit for bit, the same refusals as ValueError
# or TypeError naming the element, inputs left unchanged, no leak, the GIL released while a morph is prepared
# and Ctrl-C honoured during its setup.
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import isometric_morphing as im

TOOL = os.environ.get("ISOMETRIC_MORPH_TOOL")
METHODS = ["polygon", "tree", "average", "exponential", "least-squares", "refined", "gauss-newton", "auto",
           "linear", "deformation-gradient"]


def grid(columns, rows, quads=False):
    """A plate of columns x rows cells: its flat vertices and its faces (two triangles or one quad a cell)."""
    V = np.array([[x, y, 0.0] for y in range(rows + 1) for x in range(columns + 1)], float)
    F = []
    for y in range(rows):
        for x in range(columns):
            a = y * (columns + 1) + x
            b, c, d = a + 1, a + columns + 2, a + columns + 1
            F += [[a, b, c, d]] if quads else [[a, b, c], [a, c, d]]
    return V, F


def rolled(V, angle, stretch=0.0):
    """V rolled around the y axis by `angle` over its width, its y stretched by up to `stretch`."""
    width = V[:, 0].max()
    radius = width / angle
    x, y = V[:, 0], V[:, 1] * (1 + stretch * V[:, 0] / width)
    return np.stack([radius * np.sin(x / radius), y, radius * (1 - np.cos(x / radius))], axis=1)


def strip(n):
    """A strip of 2n triangles, flat and rolled: a triangulated polygon."""
    V = np.array([[i, j, 0.0] for i in range(n + 1) for j in (0, 1)], float)
    F = []
    for i in range(n):
        a = 2 * i
        F += [[a, a + 2, a + 1], [a + 1, a + 2, a + 3]]
    return V, rolled(V, 2.5), F


def write_off(path, V, F):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        for p in V:
            out.write("%.17g %.17g %.17g\n" % tuple(p))
        for f in F:
            out.write("%d %s\n" % (len(f), " ".join(str(i) for i in f)))


def read_off(path):
    with open(path) as lines:
        words = lines.read().split()
    n = int(words[1])
    return np.array([float(w) for w in words[4:4 + 3 * n]]).reshape(n, 3)


def tool_frames(tmp_path, poses, F, options):
    """The frames the tool writes for `poses` (two or more keys) with `options`, as arrays."""
    files = []
    for k, V in enumerate(poses):
        files.append(str(tmp_path / ("key%d.off" % k)))
        write_off(files[-1], V, F)
    out = tmp_path / "frames"
    subprocess.run([TOOL, *files, "-q", "-o", str(out), "--overwrite", *options], check=True)
    names = sorted(os.listdir(out)) if out.exists() else []  # -f none writes no frame
    return [read_off(out / name) for name in names if name.endswith(".off")]


needs_tool = pytest.mark.skipif(not TOOL, reason="SKIPPED: ISOMETRIC_MORPH_TOOL is not set")


@needs_tool
@pytest.mark.parametrize("method", METHODS)
def test_frames_equal_the_tools_bit_for_bit(tmp_path, method):
    if method == "polygon":
        V0, V1, F = strip(12)
    else:
        V0, F = grid(3, 2)
        V1 = rolled(V0, 2.0, 0.1)
    times = [0, 0.25, 0.5, 0.75, 1]
    expected = tool_frames(tmp_path, [V0, V1], F, ["-m", method, "--times", ",".join(map(repr, times))])
    frames = im.Morph(V0, V1, np.array(F), method=method, threads=2).poses(times)
    assert frames.shape == (len(times), len(V0), 3)
    for k, frame in enumerate(frames):
        assert np.array_equal(frame, expected[k]), (method, times[k], np.abs(frame - expected[k]).max())


@needs_tool
def test_keyframes_and_quads_equal_the_tools(tmp_path):
    V0, F = grid(5, 3, quads=True)
    keys = [V0, rolled(V0, 1.0), rolled(V0, 2.5, 0.05)]
    times = [k / 6 for k in range(7)]
    expected = tool_frames(tmp_path, keys, F, ["--key-times", "0,0.3,1", "--times", ",".join(map(repr, times))])
    morph = im.Morph(keys=keys, F=F, key_times=[0, 0.3, 1])
    assert morph.key_times == [0, 0.3, 1]
    frames = morph.poses(times)
    for k in range(7):
        assert np.array_equal(frames[k], expected[k]), k
    assert np.allclose(morph.pose(0.3), keys[1], rtol=0, atol=1e-12)  # a key's frame is that key


def test_poses_do_not_depend_on_the_threads():
    V0, F = grid(8, 8)
    V1 = rolled(V0, 2.0, 0.05)
    times = np.linspace(0, 1, 9)
    one = im.Morph(V0, V1, F, threads=1).poses(times)
    two = im.Morph(V0, V1, F, threads=2).poses(times)
    assert np.array_equal(one, two)
    assert np.array_equal(one[4], im.Morph(V0, V1, F).pose(0.5))


def expect(error, part, *args, **kwargs):
    with pytest.raises(error) as raised:
        im.Morph(*args, **kwargs)
    assert part in str(raised.value), str(raised.value)


def test_bad_input_is_refused_naming_the_element_and_left_unchanged():
    V0, F = grid(2, 2)
    V1 = rolled(V0, 1.0)
    F = np.array(F)
    nan = V1.copy()
    nan[4, 1] = np.nan
    before = (V0.copy(), nan.copy(), F.copy())
    expect(ValueError, "'V1': vertex 4 has a coordinate that is not finite", V0, nan, F)
    assert np.array_equal(V0, before[0]) and np.array_equal(nan, before[1], equal_nan=True) and np.array_equal(F, before[2])
    degenerate = V1.copy()
    degenerate[1] = degenerate[0]
    expect(ValueError, "degenerate in the target", V0, degenerate, F)
    expect(ValueError, "'V1': face 6 refers to vertex 8", V0, V1[:8], F)
    expect(ValueError, "vertex 0 is non-manifold", np.vstack([V0, [[-1, -1, 0], [-2, 0, 1]]]),
           np.vstack([V1, [[-1, -1, 0], [-2, 0, 1]]]), np.vstack([F, [[0, 9, 10]]]))
    expect(ValueError, "must have shape (n, 3)", V0[:, :2], V1, F)
    expect(TypeError, "must be an array of numbers", [["a", "b", "c"]] * 9, V1, F)
    expect(TypeError, "F must hold integers", V0, V1, F.astype(float))
    expect(ValueError, "negative vertex index -1", V0, V1, [[0, 1, -1]])
    expect(ValueError, "unknown method 'fastest'", V0, V1, F, method="fastest")
    expect(ValueError, "bending_weight", V0, V1, F, bending_weight=-1)
    expect(ValueError, "takes two poses only", keys=[V0, V1, V0], F=F, method="linear")
    expect(ValueError, "must increase", keys=[V0, V1, V0], F=F, key_times=[0, 0.5, 0.5])
    with pytest.raises(ValueError, match="t must lie in"):
        im.Morph(keys=[V0, V1, V0], F=F).pose(1.5)


def test_the_keywords_reach_the_library_and_bad_values_are_refused():
    V0, F = grid(5, 4)
    V1 = rolled(V0, 2.5, 0.1)
    loose = im.Morph(V0, V1, F, iterations=20, tolerance=0.5).pose(0.5)
    tight = im.Morph(V0, V1, F, iterations=20, tolerance=0).pose(0.5)
    once = im.Morph(V0, V1, F, iterations=1).pose(0.5)
    assert not np.array_equal(loose, tight)  # the tolerance stopped the loose one early
    assert np.array_equal(im.Morph(V0, V1, F, iterations=20, tolerance=0).pose(0.5), tight)
    assert not np.array_equal(once, tight)
    for keyword, value, message in [("bending_weight", -1, "bending_weight must be"),
                                    ("tolerance", float("nan"), "tolerance must be"),
                                    ("budget", 0, r"budget must lie in \[1, "),
                                    ("method", "fast", "unknown method 'fast'")]:
        with pytest.raises(ValueError, match=message):
            im.Morph(V0, V1, F, **{keyword: value})


def test_float32_and_strided_arrays_are_converted():
    V0, F = grid(3, 3)
    V1 = rolled(V0, 1.5)
    expected = im.Morph(V0, V1, F).pose(0.5)
    padded = np.zeros((len(V0), 6))
    padded[:, ::2] = V0
    assert np.array_equal(im.Morph(padded[:, ::2], V1, F).pose(0.5), expected)
    single = im.Morph(V0.astype(np.float32), V1.astype(np.float32), F).pose(0.5)
    assert np.abs(single - expected).max() < 1e-5


def test_the_gil_is_released_while_a_morph_is_prepared():
    V0, F = grid(60, 60)
    V1 = rolled(V0, 2.5, 0.05)
    done = threading.Event()
    count = [0]

    def other():
        while not done.is_set():
            count[0] += 1

    thread = threading.Thread(target=other)
    thread.start()
    start = time.perf_counter()
    im.Morph(V0, V1, F, method="gauss-newton", threads=1)
    seconds = time.perf_counter() - start
    done.set()
    thread.join()
    # Python counts millions a second when it runs; a held GIL would leave it a switch interval's worth.
    assert count[0] > 100000 * seconds, (count[0], seconds)


@needs_tool
@pytest.mark.parametrize("quads", [False, True])
def test_write_gltf_gives_the_tools_asset_byte_for_byte(tmp_path, quads):
    V0, F = grid(4, 3, quads)
    V1 = rolled(V0, 2.0, 0.1)
    times = [k / 8 for k in range(9)]
    tool_frames(tmp_path, [V0, V1], F, ["-f", "glb", "--duration", "3", "--times", ",".join(map(repr, times))])
    poses = im.Morph(V0, V1, F).poses(times)
    im.write_gltf(str(tmp_path / "python.glb"), F, poses, duration=3)
    assert (tmp_path / "python.glb").read_bytes() == (tmp_path / "frames" / "morph.glb").read_bytes()
    im.write_gltf(str(tmp_path / "python.gltf"), F, poses)
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith("python")) == \
        ["python.bin", "python.glb", "python.gltf"]


def test_write_gltf_refuses_what_it_cannot_write(tmp_path):
    V0, F = grid(2, 2)
    poses = np.stack([V0, rolled(V0, 1.0)])
    with pytest.raises(ValueError, match="must end in .glb or .gltf"):
        im.write_gltf(str(tmp_path / "a.obj"), F, poses)
    with pytest.raises(ValueError, match=r"shape \(N, n, 3\)"):
        im.write_gltf(str(tmp_path / "a.glb"), F, V0)
    with pytest.raises(OSError, match="is not an existing folder"):
        im.write_gltf(str(tmp_path / "missing" / "a.glb"), F, poses)
    assert list(tmp_path.iterdir()) == []


def bumpy(V, height, waves):
    """V with bumps of `height` along z: `waves` periods across its extent."""
    extent = V[:, :2].max(axis=0)
    phase = 2 * np.pi * waves * V[:, :2] / extent
    W = V.copy()
    W[:, 2] += height * np.sin(phase[:, 0]) * np.sin(phase[:, 1])
    return W


def two_components():
    """Two strips side by side (no shared vertex): a mesh of two connected components, flat and rolled."""
    V0, V1, F = strip(4)
    shift = np.array([0.0, 3.0, 0.0])
    n = len(V0)
    return (np.vstack([V0, V0 + shift]), np.vstack([V1, V1 + shift]),
            F + [[a + n, b + n, c + n] for a, b, c in F])


def test_number_of_components_counts_the_parts_for_every_method():
    V0, V1, F = two_components()
    for method in METHODS:
        if method == "polygon":  # one component only
            with pytest.raises(ValueError, match="2 connected components"):
                im.Morph(V0, V1, F, method=method)
        else:
            assert im.Morph(V0, V1, F, method=method).number_of_components == 2, method
    W0, W1, G = strip(4)
    assert im.Morph(W0, W1, G).number_of_components == 1


@needs_tool
@pytest.mark.parametrize("method", ["refined", "linear"])
def test_metrics_equal_the_tools_metrics_file(tmp_path, method):
    import json
    V0, F = grid(6, 5)
    V1 = rolled(V0, 2.0, 0.1)
    times = [0, 0.25, 0.5, 1]
    tool_frames(tmp_path, [V0, V1], F, ["-m", method, "--times", ",".join(map(repr, times)), "-f", "none",
                                        "--metrics", str(tmp_path / "metrics.json"), "--check-intersections"])
    frames = json.loads((tmp_path / "metrics.json").read_text())["frames"]
    morph = im.Morph(V0, V1, F, method=method)
    for t, expected in zip(times, frames):
        assert morph.metrics(t, check_intersections=True) == expected
        assert morph.metrics(t, morph.pose(t)) == {k: v for k, v in expected.items() if k != "self_intersects"}
    if method == "refined":
        assert frames[2]["off_tree_error_share"] is not None and frames[2]["rms_rel_length_error"] > 0


def test_metrics_of_a_given_frame_see_its_errors():
    V0, V1, F = strip(6)
    morph = im.Morph(V0, V1, F)  # a polygon: exact
    assert morph.metrics(0.5)["max_rel_length_error"] < 1e-12
    stretched = morph.pose(0.5) * [1.1, 1, 1]
    assert morph.metrics(0.5, stretched)["max_rel_length_error"] > 0.01
    with pytest.raises(ValueError, match="V must have 14 rows"):
        morph.metrics(0.5, stretched[:3])
    stretched[2, 1] = np.nan
    with pytest.raises(ValueError, match="V: vertex 2 has a coordinate that is not finite"):
        morph.metrics(0.5, stretched)


def test_a_morph_outlives_and_ignores_the_arrays_it_was_made_from():
    import gc
    V0, F = grid(5, 4)
    V1 = rolled(V0, 2.0, 0.1)
    expected = im.Morph(V0.copy(), V1.copy(), [list(f) for f in F]).pose(0.4)
    A, B, G = V0.copy(), V1.copy(), np.array(F)
    morph = im.Morph(A, B, G)
    A[:] = 0  # changed after the setup: the morph copied what it needs
    del A, B, G
    gc.collect()
    assert np.array_equal(morph.pose(0.4), expected)


def resident_bytes():
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_a_thousand_morphs_do_not_leak():
    V0, F = grid(4, 4)
    V1 = rolled(V0, 2.0, 0.1)
    for _ in range(100):  # the allocator's and the module's first allocations
        im.Morph(V0, V1, F).poses([0.5])
    before = resident_bytes()
    for _ in range(1000):
        morph = im.Morph(V0, V1, F, method="gauss-newton")
        morph.poses([0.25, 0.75])
        morph.metrics(0.5)
    grown = resident_bytes() - before
    # a morph of this plate holds tens of kilobytes: a leak of one per construction would add tens of megabytes
    assert grown < 4 << 20, grown


def test_ctrl_c_stops_a_long_setup_at_once():
    import signal
    V0, F = grid(90, 90)
    V1 = bumpy(rolled(V0, 3.0, 0.1), 2.0, 3)
    start = time.perf_counter()
    im.Morph(V0, V1, F, method="gauss-newton", threads=1)
    setup = time.perf_counter() - start
    sent = []

    def interrupt():
        time.sleep(0.2)
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    thread = threading.Thread(target=interrupt)
    thread.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        im.Morph(V0, V1, F, method="gauss-newton", threads=1)
    stopped = time.perf_counter()
    thread.join()
    delay = stopped - sent[0]
    message = "KeyboardInterrupt %.2f s after SIGINT, %.2f s after the start of a %.2f s setup" % (
        delay, stopped - start, setup)
    assert delay < 0.5 and stopped - start < 0.6 * setup, message


def test_progress_is_told_the_share_done_and_can_stop_the_setup():
    V0, F = grid(40, 40)
    V1 = bumpy(rolled(V0, 3.0, 0.1), 1.0, 2)
    shares = []
    im.Morph(V0, V1, F, method="gauss-newton", threads=1, progress=shares.append)
    assert shares[0] == 0 and shares[-1] == 1 and shares == sorted(shares) and len(shares) >= 3, shares
    with pytest.raises(im.SetupCancelled, match="cancelled"):
        im.Morph(V0, V1, F, method="gauss-newton", progress=lambda share: share < 0.5)

    def fails(share):
        if share > 0.1:
            raise ArithmeticError("stop here")
    with pytest.raises(ArithmeticError, match="stop here"):
        im.Morph(V0, V1, F, method="gauss-newton", progress=fails)
    with pytest.raises(TypeError, match="progress must be None or a callable"):
        im.Morph(V0, V1, F, progress=3)
    assert np.array_equal(im.Morph(V0, V1, F, progress=lambda s: None).pose(0.5), im.Morph(V0, V1, F).pose(0.5))
