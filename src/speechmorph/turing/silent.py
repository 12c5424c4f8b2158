"""Silent stimuli: a clip's video stream without its audio, for the lipreading test."""

from __future__ import annotations

from pathlib import Path

import av

from ..atomic import atomic_file


def silent_copy(src: str | Path, dst: str | Path) -> None:
    """``src``'s video stream alone, remuxed without re-encoding into ``dst`` (mp4, moov first,
    no audio stream at all: nothing a player could unmute); atomically."""
    with av.open(str(src)) as inp, atomic_file(dst) as tmp, \
            av.open(str(tmp), "w", format="mp4", options={"movflags": "faststart"}) as out:
        vin = inp.streams.video[0]
        vout = out.add_stream_from_template(vin)
        for packet in inp.demux(vin):
            if packet.dts is None:                      # the demuxer's flush packet
                continue
            packet.stream = vout
            out.mux(packet)
