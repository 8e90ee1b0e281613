#!/usr/bin/env python3
"""Builds the small ONNX models the learned-detector tests load (Debian python3-onnx).

grid_yolov5.onnx: a hand-weighted one-class detector in the YOLOv5 output layout. It
  scores each 8x8 cell of a 128x72 input by its mean redness (R - (G + B) / 2) and gives a
  box three cells wide centred on the cell: real convolution, pooling and activation
  operators, so the loading, pre-processing and decoding paths are the ones a trained
  model takes. It finds red hulls (the tug's paint) and nothing on blue-green water.
const_ssd.onnx: the SSD DetectionOutput layout [1, 1, N, 7] with fixed rows (the input
  only passes through a zero-weight convolution), for exact decoding checks.

Usage: make_onnx_models.py OUT_DIR
"""
import sys
from pathlib import Path

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

OPSET = 11  # what OpenCV 4.6's importer reads
GRID_W, GRID_H, STRIDE = 16, 9, 8
REDNESS_THRESHOLD = 0.12  # mean redness (0..1 scale) of a cell at objectness 0.5
REDNESS_GAIN = 40.0
# Rows of const_ssd.onnx: image id, label, score, x_min, y_min, x_max, y_max (0..1).
SSD_ROWS = [
    [0, 1, 0.9, 0.10, 0.20, 0.30, 0.60],
    [0, 2, 0.8, 0.50, 0.40, 0.90, 0.70],
    [0, 1, 0.3, 0.60, 0.10, 0.70, 0.20],  # below a 0.5 threshold
    [0, 1, 0.7, 0.12, 0.22, 0.31, 0.61],  # overlaps the first: suppressed
]


def tensor(name, array):
    return numpy_helper.from_array(np.asarray(array, dtype=np.float32), name)


def save(graph, path):
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", OPSET)],
                              producer_name="helmsman-tests")
    model.ir_version = 6
    onnx.checker.check_model(model)
    onnx.save(model, str(path))


def grid_model(path):
    h, w = GRID_H * STRIDE, GRID_W * STRIDE
    ys, xs = np.meshgrid(np.arange(GRID_H), np.arange(GRID_W), indexing="ij")
    centre_x = ((xs + 0.5) * STRIDE).reshape(1, 1, GRID_H, GRID_W)
    centre_y = ((ys + 0.5) * STRIDE).reshape(1, 1, GRID_H, GRID_W)
    size = np.full((1, 1, GRID_H, GRID_W), 3.0 * STRIDE)
    inits = [
        tensor("redness_w", np.array([1.0, -0.5, -0.5]).reshape(1, 3, 1, 1)),
        tensor("threshold", [REDNESS_THRESHOLD]),
        tensor("gain", [REDNESS_GAIN]),
        tensor("zero", [0.0]),
        tensor("one", [1.0]),
        tensor("cx_c", centre_x),
        tensor("cy_c", centre_y),
        tensor("size_c", size),
        numpy_helper.from_array(np.array([1, 6, GRID_W * GRID_H], dtype=np.int64), "rows_shape"),
    ]
    n = helper.make_node
    nodes = [
        n("Conv", ["images", "redness_w"], ["redness"], kernel_shape=[1, 1]),
        n("AveragePool", ["redness"], ["cell"], kernel_shape=[STRIDE, STRIDE],
          strides=[STRIDE, STRIDE]),
        n("Sub", ["cell", "threshold"], ["above"]),
        n("Mul", ["above", "gain"], ["logit"]),
        n("Sigmoid", ["logit"], ["objectness"]),
        # Box columns computed from the cell tensor so that no branch is constant.
        n("Mul", ["cell", "zero"], ["nothing"]),
        n("Add", ["nothing", "cx_c"], ["cx"]),
        n("Add", ["nothing", "cy_c"], ["cy"]),
        n("Add", ["nothing", "size_c"], ["bw"]),
        n("Add", ["nothing", "size_c"], ["bh"]),
        n("Add", ["nothing", "one"], ["class0"]),
        n("Concat", ["cx", "cy", "bw", "bh", "objectness", "class0"], ["columns"], axis=1),
        n("Reshape", ["columns", "rows_shape"], ["by_column"]),
        n("Transpose", ["by_column"], ["output"], perm=[0, 2, 1]),
    ]
    graph = helper.make_graph(
        nodes, "grid_yolov5",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, h, w])],
        [helper.make_tensor_value_info("output", TensorProto.FLOAT, [1, GRID_W * GRID_H, 6])],
        inits)
    save(graph, path)


def ssd_model(path):
    rows = len(SSD_ROWS)
    n = helper.make_node
    inits = [
        tensor("zero_w", np.zeros((1, 3, 1, 1))),
        tensor("rows", np.array(SSD_ROWS).reshape(1, 1, rows, 7)),
    ]
    nodes = [
        n("Conv", ["image", "zero_w"], ["zeros"], kernel_shape=[1, 1]),
        n("Add", ["zeros", "rows"], ["detections"]),
    ]
    # The input is 7 wide and N high, so the zero map has the output's shape.
    graph = helper.make_graph(
        nodes, "const_ssd",
        [helper.make_tensor_value_info("image", TensorProto.FLOAT, [1, 3, rows, 7])],
        [helper.make_tensor_value_info("detections", TensorProto.FLOAT, [1, 1, rows, 7])],
        inits)
    save(graph, path)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    grid_model(out / "grid_yolov5.onnx")
    ssd_model(out / "const_ssd.onnx")


if __name__ == "__main__":
    main()
