"""Native (numba ``cfunc``) MuJoCo control callbacks that read mjModel/mjData directly.

MuJoCo calls the control callback with raw ``const mjModel*`` and ``mjData*``. A numba
``cfunc`` can read their fields if it knows where they lie in the structs: the word
offsets of the pointers ``qpos``, ``qvel``, ``qfrc_applied``, ``userdata``, of the double
``time`` and of the sizes ``nq``, ``nv`` and ``nuserdata``. They are computed from the struct
declarations that ``mujoco.introspect`` carries for this MuJoCo build (C layout rules:
each field at the next multiple of its alignment), never hard-coded, and checked on the
live data before every run (:func:`check_layout`): the pointers must be numpy's
addresses of the arrays, ``time`` and the sizes their values. Nothing is read beyond
``sizeof(mjData)``, nor beyond ``nuserdata`` in mjModel.

The callback finds its own parameters and state through ``d.userdata``:
``userdata[0]`` = :data:`MAGIC`, ``[1]`` = address of the float64 parameter array,
``[2]`` its length, ``[3]`` = address of the float64 state array, ``[4]`` its length,
``[5]`` = nq the arrays were sized for (as int64 bit patterns). A model without that
signature, or of another size, is left alone: the process-global callback cannot act on a
model it was not built for, and two runs in two threads each find their own arrays.
"""

from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass
from functools import lru_cache

import mujoco
import numpy as np
from mujoco.introspect import ast_nodes, structs
from numba import carray, cfunc, types
from numba.core import cgutils
from numba.extending import intrinsic

from ..mjcf.builder import USERDATA_SLOTS as USERDATA_SIZE

#: Marks a MjData whose userdata points at bearing_mj arrays (the bits of an int64).
MAGIC = 0x6265_6172_696E_6731  # "bearing1"
#: Sizes (= alignments) of the scalar types of MuJoCo's structs (64-bit builds).
_SCALAR_BYTES = {"mjtNum": 8, "mjtSize": 8, "size_t": 8, "uintptr_t": 8, "uint64_t": 8,
                 "int": 4, "float": 4, "mjtBool": 1, "mjtByte": 1, "char": 1}
#: A distinctive time written into the data while its layout is checked.
_PROBE_TIME = 1234.5678125


class LayoutError(RuntimeError):
    """This MuJoCo build's structs are not laid out as the callback expects."""


@intrinsic
def address_as_pointer(typingctx, address):
    """Reinterpret an int64 address as a ``void*`` (numba's documented recipe).

    Parameters
    ----------
    typingctx : numba.core.typing.Context
        numba's typing context (passed by ``@intrinsic``).
    address : numba.types.Integer
        The type of the address argument.

    Returns
    -------
    tuple
        The signature ``voidptr(address)`` and its code generator.
    """
    sig = types.voidptr(address)

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], cgutils.voidptr_t)

    return sig, codegen


@dataclass(frozen=True)
class StructLayout:
    """Word (8-byte) offsets of the fields the callback reads, and the struct sizes.

    Attributes
    ----------
    data_qpos, data_qvel, data_qfrc_applied, data_userdata, data_time : int
        Word offsets of those pointers (and of the time) in mjData.
    data_words : int
        sizeof(mjData) / 8.
    model_nq, model_nv, model_nuserdata : int
        Word offsets of nq, nv and nuserdata in mjModel.
    model_words : int
        Words of mjModel the callback may read (through nuserdata).
    """

    data_qpos: int
    data_qvel: int
    data_qfrc_applied: int
    data_userdata: int
    data_time: int
    data_words: int
    model_nq: int
    model_nv: int
    model_nuserdata: int
    model_words: int


def _size_and_alignment(kind) -> tuple[int, int]:
    """C size and alignment of an introspect type (scalar, pointer, array or struct)."""
    if isinstance(kind, ast_nodes.PointerType):
        return 8, 8
    if isinstance(kind, ast_nodes.ArrayType):
        size, align = _size_and_alignment(kind.inner_type)
        return size * math.prod(kind.extents), align
    if isinstance(kind, ast_nodes.ValueType):
        if kind.name in _SCALAR_BYTES:
            return _SCALAR_BYTES[kind.name], _SCALAR_BYTES[kind.name]
        if kind.name in structs.STRUCTS:
            return _struct_offsets(kind.name)[1:]
    if isinstance(kind, ast_nodes.AnonymousStructDecl):
        return _fields_offsets(kind.fields)[1:]
    raise LayoutError(f"MuJoCo {mujoco.__version__}: no C layout known for {kind}")


def _fields_offsets(fields) -> tuple[dict[str, int], int, int]:
    offsets: dict[str, int] = {}
    at = 0
    alignment = 1
    for f in fields:
        size, align = _size_and_alignment(f.type)
        at = -(-at // align) * align
        offsets[f.name] = at
        at += size
        alignment = max(alignment, align)
    return offsets, -(-at // alignment) * alignment, alignment


@lru_cache(maxsize=None)
def _struct_offsets(name: str) -> tuple[dict[str, int], int, int]:
    """Byte offsets of the fields of MuJoCo struct ``name``, its size and alignment."""
    return _fields_offsets(structs.STRUCTS[name].fields)


@lru_cache(maxsize=1)
def struct_layout() -> StructLayout:
    """The field offsets of this MuJoCo build, from ``mujoco.introspect``.

    Returns
    -------
    StructLayout
        The offsets; a field that is not an aligned 8-byte word raises LayoutError.
    """
    data, data_size, _ = _struct_offsets("mjData")
    model, _, _ = _struct_offsets("mjModel")

    def word(offsets: dict[str, int], name: str, struct: str) -> int:
        if name not in offsets or offsets[name] % 8:
            raise LayoutError(f"MuJoCo {mujoco.__version__}: {struct}.{name} is not an "
                              "aligned 8-byte field")
        return offsets[name] // 8

    nuserdata = word(model, "nuserdata", "mjModel")
    return StructLayout(
        data_qpos=word(data, "qpos", "mjData"), data_qvel=word(data, "qvel", "mjData"),
        data_qfrc_applied=word(data, "qfrc_applied", "mjData"),
        data_userdata=word(data, "userdata", "mjData"), data_time=word(data, "time", "mjData"),
        data_words=data_size // 8, model_nq=word(model, "nq", "mjModel"),
        model_nv=word(model, "nv", "mjModel"), model_nuserdata=nuserdata, model_words=nuserdata + 1)


def _word(address: int, index: int) -> int:
    return ctypes.c_int64.from_address(address + 8 * index).value


def check_layout(model: mujoco.MjModel, data: mujoco.MjData) -> StructLayout:
    """Refuse a MuJoCo build whose structs are not where :func:`struct_layout` puts them.

    Reads only the words of the fields themselves, on ``model`` and ``data`` (whose time
    is set to a probe value meanwhile, then restored).

    Parameters
    ----------
    model : mujoco.MjModel
        A model of this build.
    data : mujoco.MjData
        Its data.

    Returns
    -------
    StructLayout
        The layout, checked.

    Raises
    ------
    LayoutError
        A pointer, the time, nq or nuserdata is not where the layout puts it.
    """
    layout = struct_layout()
    d, m = data._address, model._address
    for name, word in (("qpos", layout.data_qpos), ("qvel", layout.data_qvel),
                       ("qfrc_applied", layout.data_qfrc_applied),
                       ("userdata", layout.data_userdata)):
        if _word(d, word) != getattr(data, name).ctypes.data:
            raise LayoutError(f"unknown MuJoCo {mujoco.__version__} layout: mjData.{name} "
                              "is not where mujoco.introspect puts it")
    saved = data.time
    data.time = _PROBE_TIME
    try:
        time_ok = ctypes.c_double.from_address(d + 8 * layout.data_time).value == _PROBE_TIME
    finally:
        data.time = saved
    if not time_ok:
        raise LayoutError(f"unknown MuJoCo {mujoco.__version__} layout: mjData.time")
    if (_word(m, layout.model_nq) != model.nq or _word(m, layout.model_nv) != model.nv
            or _word(m, layout.model_nuserdata) != model.nuserdata):
        raise LayoutError(f"unknown MuJoCo {mujoco.__version__} layout: mjModel.nq, nv or "
                          "nuserdata")
    return layout


def attach(data: mujoco.MjData, params: np.ndarray, state: np.ndarray) -> None:
    """Point ``data.userdata`` at the callback's parameter and state arrays.

    The caller keeps both arrays alive for as long as the callback may run.

    Parameters
    ----------
    data : mujoco.MjData
        The data to mark; its userdata receives the signature, the arrays' addresses and
        sizes, and nq.
    params : numpy.ndarray
        The kernel's parameter array, contiguous float64 (in its layout's units).
    state : numpy.ndarray
        The kernel's state array, contiguous float64 (in its layout's units).

    Raises
    ------
    ValueError
        Too few userdata slots, or an array that is not contiguous float64.
    """
    if data.userdata.size < USERDATA_SIZE:
        raise ValueError(f"the model needs nuserdata >= {USERDATA_SIZE} for bearing_mj")
    for array in (params, state):
        if array.dtype != np.float64 or not array.flags.c_contiguous:
            raise ValueError("callback arrays must be contiguous float64")
    words = data.userdata.view(np.int64)
    words[:USERDATA_SIZE] = [MAGIC, params.ctypes.data, params.size, state.ctypes.data,
                             state.size, data.qpos.size]


def detach(data: mujoco.MjData) -> None:
    """Remove the signature, so that the callback leaves ``data`` alone.

    Parameters
    ----------
    data : mujoco.MjData
        The data whose userdata slots are zeroed.
    """
    data.userdata[:USERDATA_SIZE] = 0.0


def make_callback(kernel):
    """Compile a native MuJoCo control callback around ``kernel``.

    ``kernel(time, qpos, qvel, qfrc_applied, params, state)`` is an ``@njit`` function
    that writes the generalised forces; the callback resolves the arrays from the
    structs and calls it only for a MjData carrying the bearing_mj signature.

    Parameters
    ----------
    kernel : numba.core.registry.CPUDispatcher
        The ``@njit`` kernel.

    Returns
    -------
    numba.core.ccallback.CFunc
        The compiled ``void(const mjModel*, mjData*)`` callback.
    """
    layout = struct_layout()
    qpos_w, qvel_w, qfrc_w = layout.data_qpos, layout.data_qvel, layout.data_qfrc_applied
    user_w, time_w = layout.data_userdata, layout.data_time
    nq_w, nv_w, nuser_w = layout.model_nq, layout.model_nv, layout.model_nuserdata
    data_words, model_words = layout.data_words, layout.model_words

    @cfunc(types.void(types.voidptr, types.voidptr))
    def callback(m, d):
        mw = carray(m, (model_words,), dtype=np.int64)
        nq = mw[nq_w]
        if mw[nuser_w] < USERDATA_SIZE:
            return
        dw = carray(d, (data_words,), dtype=np.int64)
        user = carray(address_as_pointer(dw[user_w]), (USERDATA_SIZE,), dtype=np.int64)
        if user[0] != MAGIC or user[5] != nq:
            return
        params = carray(address_as_pointer(user[1]), (user[2],), dtype=np.float64)
        state = carray(address_as_pointer(user[3]), (user[4],), dtype=np.float64)
        qpos = carray(address_as_pointer(dw[qpos_w]), (nq,), dtype=np.float64)
        nv = mw[nv_w]
        qvel = carray(address_as_pointer(dw[qvel_w]), (nv,), dtype=np.float64)
        qfrc = carray(address_as_pointer(dw[qfrc_w]), (nv,), dtype=np.float64)
        time = carray(d, (data_words,), dtype=np.float64)[time_w]
        kernel(time, qpos, qvel, qfrc, params, state)

    return callback
