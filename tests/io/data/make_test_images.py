#!/usr/bin/env python3
# Makes the small image files in this folder (run by hand from here; the tests only read the results).
# Needs python3-pil, libjpeg-turbo-progs (cjpeg) and optipng from Debian. See README.md.
import os, struct, subprocess, zlib
from PIL import Image

W, H = 48, 32

def pattern(x, y, c):  # smooth ramps with a sharp-edged square: JPEG loss shows at the edges only
    square = 12 <= x < 28 and 8 <= y < 22
    return (x * 5 + y * 3 + c * 70 + (90 if square else 0)) % 256

rgb = Image.new('RGB', (W, H))
rgb.putdata([tuple(pattern(x, y, c) for c in range(3)) for y in range(H) for x in range(W)])
rgb.save('source.ppm')  # the input of cjpeg; deleted at the end
subprocess.run(['cjpeg', '-quality', '90', '-restart', '1B', '-outfile', 'restart.jpg', 'source.ppm'], check=True)
subprocess.run(['cjpeg', '-quality', '90', '-progressive', '-outfile', 'progressive.jpg', 'source.ppm'], check=True)
subprocess.run(['cjpeg', '-quality', '90', '-grayscale', '-outfile', 'grey.jpg', 'source.ppm'], check=True)
rgb.convert('CMYK').save('cmyk.jpg', quality=90)
# corrupt: restart.jpg with its second restart marker (FF D1) overwritten, so libjpeg meets an unexpected marker
data = bytearray(open('restart.jpg', 'rb').read())
at = data.index(b'\xff\xd1')
data[at + 1] = 0x55  # no marker libjpeg expects there
open('corrupt.jpg', 'wb').write(bytes(data))

def png(path, width, height, depth, colour, rows, extra=b''):
    """A PNG written by hand: rows are (filter type, raw row bytes), filtered here as PNG spec §9.2 says."""
    bpp = max(1, {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour] * depth // 8)
    out, previous = bytearray(), bytes(len(rows[0][1]))
    for ftype, raw in rows:
        f = bytearray([ftype])
        for i, v in enumerate(raw):
            a = raw[i - bpp] if i >= bpp else 0
            b, c = previous[i], (previous[i - bpp] if i >= bpp else 0)
            p = a + b - c
            pred = [0, a, b, (a + b) // 2,
                    a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else b if abs(p - b) <= abs(p - c) else c][ftype]
            f.append((v - pred) & 255)
        out += f
        previous = raw
    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body))
    ihdr = struct.pack('>IIBBBBB', width, height, depth, colour, 0, 0, 0)
    open(path, 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + extra +
                           chunk(b'IDAT', zlib.compress(bytes(out), 9)) + chunk(b'IEND', b''))
    return chunk

# 16-bit RGB, every filter type in turn
rows16 = [(y % 5, b''.join(struct.pack('>HHH', *[(x * 1361 + y * 977 + c * 20011) % 65536 for c in range(3)])
                           for x in range(W))) for y in range(H)]
png('rgb16.png', W, H, 16, 2, rows16)
# grey + alpha, 8-bit
png('grey_alpha.png', W, H, 8, 4, [(y % 5, bytes(v for x in range(W) for v in (pattern(x, y, 0), (x * 11) % 256)))
                                   for y in range(H)])
# palette of 6 colours, 4 bits per index, tRNS giving the first three partial transparency
palette = bytes([255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0, 0, 0, 0, 255, 255, 255])
def chunk(kind, body):
    return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body))
idx = [[(x // 8 + y // 8) % 6 for x in range(W)] for y in range(H)]
rows4 = [(y % 5, bytes((r[x] << 4) | r[x + 1] for x in range(0, W, 2))) for y, r in enumerate(idx)]
png('palette_trns.png', W, H, 4, 3, rows4, chunk(b'PLTE', palette) + chunk(b'tRNS', bytes([0, 128, 200])))
# the same RGB pattern as source.ppm, plain and Adam7-interlaced (optipng rewrites it)
png('rgb8.png', W, H, 8, 2, [(y % 5, bytes(pattern(x, y, c) for x in range(W) for c in range(3))) for y in range(H)])
if os.path.exists('interlaced.png'):  # optipng will not overwrite it
    os.remove('interlaced.png')
subprocess.run(['optipng', '-quiet', '-force', '-i1', '-out', 'interlaced.png', 'rgb8.png'], check=True)
os.remove('source.ppm')
