#!/usr/bin/env python3
"""The same segmentation as `regolith segment`'s default, with scikit-image and
SciPy: Otsu threshold, Euclidean distance transform, h-maxima markers,
marker-controlled watershed of -EDT restricted to the mask. Reads a MetaImage
(.mhd + .raw, 8-bit); prints the wall time of everything after reading, in
seconds (the file read is not timed, as for regolith it is a small part)."""
import os
import sys
import time

import numpy as np
from scipy import ndimage
from skimage import filters, morphology, segmentation


def read_mhd(path):
    header = {}
    with open(path) as f:
        for line in f:
            if "=" in line:
                k, v = line.split("=", 1)
                header[k.strip()] = v.strip()
    nx, ny, nz = (int(v) for v in header["DimSize"].split())
    raw = os.path.join(os.path.dirname(path), header["ElementDataFile"])
    return np.fromfile(raw, dtype=np.uint8).reshape(nz, ny, nx)


def main(path):
    gray = read_mhd(path)
    start = time.perf_counter()
    mask = gray > filters.threshold_otsu(gray)
    distance = ndimage.distance_transform_edt(mask)
    markers = ndimage.label(morphology.h_maxima(distance, 1.0))[0]
    labels = segmentation.watershed(-distance, markers, mask=mask)
    elapsed = time.perf_counter() - start
    assert labels.max() > 0
    print(f"{elapsed:.2f}")


if __name__ == "__main__":
    main(sys.argv[1])
