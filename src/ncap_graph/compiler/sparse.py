"""A CSR weight matrix whose product's gradient stays sparse, and when a layer runs as one (`use_sparse`).

torch's own backward of `csr @ x` transposes the matrix on every call (a sort and a CSR conversion) and forms the
dense product grad @ x^T before masking it to the entries: on the whole connectome's layers, ten substeps a
control step, the backward of an unrolled sequence took ~10x its forward. A compiled layer's pattern is fixed, so
its transpose's layout is computed once (`Pattern`), and the backward is one sampled product for the entries'
gradient (`torch.sparse.sampled_addmm`: grad @ x^T at the entries only) and one CSR product for the input's.
Without autograd `SparseWeight` runs torch's CSR kernels as before.
"""

from __future__ import annotations

import warnings
from typing import Literal, NamedTuple

import torch
from torch import Tensor

__all__ = ["SPARSE_MAX_DENSITY", "SPARSE_MIN_ENTRIES", "Execution", "Pattern", "SparseWeight", "csr_layout", "use_sparse"]

Execution = Literal["auto", "dense", "sparse"]
# Above this many matrix entries and below this density a layer runs as CSR (see bench/scale.py).
SPARSE_MIN_ENTRIES = 65_536
SPARSE_MAX_DENSITY = 0.05


def use_sparse(execution: str, n: int, m: int, density: float) -> bool:
    """Whether a layer of n x m entries at `density` runs as CSR under `execution`.

    'auto' picks CSR from `SPARSE_MIN_ENTRIES` entries at a density of at most `SPARSE_MAX_DENSITY`.

    Args:
        execution: 'auto', 'dense' or 'sparse'.
        n: The layer's rows (units).
        m: Its columns (the previous layer's units).
        density: The share of its entries that are synapses.

    Returns:
        True for CSR, False for a dense masked matrix.

    Examples:
        >>> from ncap_graph.compiler.sparse import use_sparse
        >>> use_sparse("auto", 300, 300, 0.01), use_sparse("auto", 100, 100, 0.01), use_sparse("sparse", 2, 2, 1.0)
        (True, False, True)
    """
    return execution == "sparse" or (execution == "auto" and n * m >= SPARSE_MIN_ENTRIES and density <= SPARSE_MAX_DENSITY)


def csr_layout(rows: Tensor, cols: Tensor, n: int, m: int) -> tuple[Tensor, Tensor, Tensor]:
    """CSR row pointers, columns in row order, and the order that sorts entries so.

    Args:
        rows: Each entry's row.
        cols: Each entry's column.
        n: The matrix's rows.
        m: The matrix's columns.

    Returns:
        (crow (n + 1,), the columns in CSR order, the permutation from the given order to CSR order).

    Examples:
        >>> import torch
        >>> from ncap_graph.compiler.sparse import csr_layout
        >>> csr_layout(torch.tensor([1, 0, 1]), torch.tensor([0, 2, 1]), 2, 3)
        (tensor([0, 1, 3]), tensor([2, 0, 1]), tensor([1, 0, 2]))
    """
    order = torch.argsort(rows * m + cols)
    crow = torch.zeros(n + 1, dtype=torch.long, device=rows.device)
    crow[1:] = torch.bincount(rows, minlength=n).cumsum(0)
    return crow, cols[order].contiguous(), order


def _csr(crow: Tensor, col: Tensor, values: Tensor, shape: tuple[int, int]) -> Tensor:
    return torch.sparse_csr_tensor(crow, col, values, shape, check_invariants=False)


with warnings.catch_warnings():  # torch warns once a process that CSR support is in beta: spent here, not in a user's step
    warnings.simplefilter("ignore", UserWarning)
    _csr(torch.tensor([0, 1]), torch.tensor([0]), torch.ones(1), (1, 1))


class Pattern(NamedTuple):
    """A sparse matrix's fixed layout: its CSR indices, each entry's row, and its transpose's CSR.

    Attributes:
        shape: (rows, columns).
        crow: CSR row pointers (rows + 1,).
        col: Each entry's column, in CSR order.
        rows: Each entry's row, in CSR order.
        t_crow: The transpose's row pointers (columns + 1,).
        t_col: The transpose's columns (the matrix's rows), in its CSR order.
        t_order: The matrix's entries in the transpose's CSR order: `values[t_order]` are the transpose's values.

    Examples:
        >>> import torch
        >>> from ncap_graph.compiler.sparse import Pattern
        >>> pattern = Pattern.of(torch.tensor([0, 1, 3]), torch.tensor([2, 0, 1]), (2, 3))
        >>> pattern.rows.tolist(), pattern.t_order.tolist()
        ([0, 1, 1], [1, 2, 0])
    """

    shape: tuple[int, int]
    crow: Tensor
    col: Tensor
    rows: Tensor
    t_crow: Tensor
    t_col: Tensor
    t_order: Tensor

    @classmethod
    def of(cls, crow: Tensor, col: Tensor, shape: tuple[int, int]) -> Pattern:
        """The pattern of a CSR layout, its transpose's computed here once.

        Args:
            crow: CSR row pointers.
            col: Each entry's column, in CSR order.
            shape: (rows, columns).

        Returns:
            The pattern.
        """
        rows = torch.repeat_interleave(torch.arange(shape[0], device=crow.device), torch.diff(crow))
        t_crow, t_col, t_order = csr_layout(col, rows, shape[1], shape[0])
        return cls(shape, crow, col, rows, t_crow, t_col, t_order)


class _Product(torch.autograd.Function):
    """`matrix @ x` for a matrix given by its entries on a fixed pattern, with a backward that stays sparse."""

    @staticmethod
    def forward(ctx, values: Tensor, x: Tensor, weight: SparseWeight) -> Tensor:  # noqa: ARG004
        # `values` is an input so that autograd routes its gradient; the product reads the same entries in `weight.csr`
        ctx.weight = weight
        ctx.save_for_backward(x)
        return _product(weight.csr, x)

    @staticmethod
    def backward(ctx, grad: Tensor) -> tuple[Tensor | None, Tensor | None, None]:
        (x,) = ctx.saved_tensors
        weight = ctx.weight
        grad_values = grad_x = None
        if ctx.needs_input_grad[0]:  # d/dW_rc = sum over the batch of grad_r x_c, at the entries only (an SDDMM)
            grad_values = torch.sparse.sampled_addmm(weight.csr, grad, x.T, beta=0.0).values()
        if ctx.needs_input_grad[1]:  # W^T grad, on the transpose's precomputed layout
            grad_x = _product(weight.transposed(), grad.contiguous())
        return grad_values, grad_x, None


def _product(csr: Tensor, x: Tensor, out: Tensor | None = None) -> Tensor:
    """`csr @ x` into `out` or a fresh buffer, neither read first (beta 0: `@` would fill zeros, then copy)."""
    target = x.new_empty(csr.shape[0], x.shape[1]) if out is None else out
    return target.addmm_(csr, x, beta=0)


class SparseWeight:
    """A weight matrix as its entries (`values`, in CSR order) on a fixed `Pattern`: products on feature-major x (m, B).

    Args:
        values: The entries, in CSR order (with their gradient, if any).
        pattern: The layout.

    Examples:
        >>> import torch
        >>> from ncap_graph.compiler.sparse import Pattern, SparseWeight
        >>> pattern = Pattern.of(torch.tensor([0, 1, 3]), torch.tensor([2, 0, 1]), (2, 3))
        >>> values = torch.tensor([1.0, 2.0, 3.0], requires_grad=True)
        >>> w = SparseWeight(values, pattern)
        >>> x = torch.ones(3, 2)
        >>> w.mm(x)
        tensor([[1., 1.],
                [5., 5.]], grad_fn=<_ProductBackward>)
        >>> w.mm(x).sum().backward()
        >>> values.grad
        tensor([2., 2., 2.])
    """

    __slots__ = ("_transposed", "csr", "pattern", "values")

    def __init__(self, values: Tensor, pattern: Pattern):
        self.values, self.pattern = values, pattern
        self.csr = _csr(pattern.crow, pattern.col, values.detach(), pattern.shape)  # torch's kernels, on the entries' data
        self._transposed: Tensor | None = None

    def transposed(self) -> Tensor:
        """The matrix's transpose as CSR, built on first use: one per weight build, however many steps backpropagate.

        Returns:
            The transpose (m, n), CSR, of the entries' data (no gradient).
        """
        if self._transposed is None:
            p = self.pattern
            self._transposed = _csr(p.t_crow, p.t_col, self.values.detach()[p.t_order], (p.shape[1], p.shape[0]))
        return self._transposed

    def _tracked(self, x: Tensor) -> bool:
        return torch.is_grad_enabled() and (self.values.requires_grad or x.requires_grad)

    def mm(self, x: Tensor, out: Tensor | None = None) -> Tensor:
        """`matrix @ x`, into `out` where given and no gradient is tracked.

        Args:
            x: (m, B).
            out: A buffer (n, B) for the result, or None.

        Returns:
            (n, B).
        """
        if self._tracked(x):
            return _Product.apply(self.values, x, self)
        return _product(self.csr, x, out)

    def addmm(self, bias: Tensor, x: Tensor, out: Tensor | None = None, inplace: bool = False) -> Tensor:
        """`bias + matrix @ x`: into `out`, or into `bias` itself with `inplace`, where no gradient is tracked.

        Args:
            bias: (n, B), or broadcastable to it.
            x: (m, B).
            out: A buffer (n, B) for the result, or None.
            inplace: Whether the result may be written into `bias`.

        Returns:
            (n, B).
        """
        if self._tracked(x):
            return bias + _Product.apply(self.values, x, self)
        if inplace:
            return bias.addmm_(self.csr, x)
        return torch.addmm(bias, self.csr, x, out=out)

    def to_dense(self) -> Tensor:
        """The matrix, dense (n, m), with its gradient to `values`.

        Returns:
            The dense matrix.
        """
        p = self.pattern
        return _csr(p.crow, p.col, self.values, p.shape).to_dense()
