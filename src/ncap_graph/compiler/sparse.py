"""A CSR weight matrix whose product's gradient stays sparse: what a large circuit's backpropagation multiplies by.

torch's own backward of `csr @ x` transposes the matrix on every call (a sort and a CSR conversion) and forms the
dense product grad @ x^T before masking it to the entries: on the whole connectome's layers, ten substeps a
control step, the backward of an unrolled sequence took ~10x its forward. A compiled layer's pattern is fixed, so
its transpose's layout is computed once (`Pattern`), and the backward is one sampled product for the entries'
gradient (`torch.sparse.sampled_addmm`: grad @ x^T at the entries only) and one CSR product for the input's.
Without autograd `SparseWeight` runs torch's CSR kernels as before.
"""

from __future__ import annotations

import warnings
from typing import NamedTuple

import torch
from torch import Tensor

__all__ = ["Pattern", "SparseWeight", "csr_layout"]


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
    def forward(ctx, values: Tensor, x: Tensor, pattern: Pattern) -> Tensor:
        ctx.pattern = pattern
        ctx.save_for_backward(values, x)
        return _csr(pattern.crow, pattern.col, values, pattern.shape) @ x

    @staticmethod
    def backward(ctx, grad: Tensor) -> tuple[Tensor | None, Tensor | None, None]:
        values, x = ctx.saved_tensors
        p = ctx.pattern
        grad_values = grad_x = None
        if ctx.needs_input_grad[0]:  # d/dW_rc = sum over the batch of grad_r x_c, at the entries only (an SDDMM)
            grad_values = torch.sparse.sampled_addmm(_csr(p.crow, p.col, values, p.shape), grad, x.T, beta=0.0).values()
        if ctx.needs_input_grad[1]:  # W^T grad, on the transpose's precomputed layout
            grad_x = _csr(p.t_crow, p.t_col, values[p.t_order], (p.shape[1], p.shape[0])) @ grad.contiguous()
        return grad_values, grad_x, None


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

    __slots__ = ("csr", "pattern", "values")

    def __init__(self, values: Tensor, pattern: Pattern):
        self.values, self.pattern = values, pattern
        self.csr = _csr(pattern.crow, pattern.col, values, pattern.shape)  # torch's kernels, for products without autograd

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
            return _Product.apply(self.values, x, self.pattern)
        target = x.new_empty(self.pattern.shape[0], x.shape[1]) if out is None else out
        return target.addmm_(self.csr, x, beta=0)  # beta 0: the buffer is not read (`@` would fill zeros, then copy)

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
            return bias + _Product.apply(self.values, x, self.pattern)
        if inplace:
            return bias.addmm_(self.csr, x)
        return torch.addmm(bias, self.csr, x, out=out)

    def to_dense(self) -> Tensor:
        """The matrix, dense (n, m), with its gradient to `values`.

        Returns:
            The dense matrix.
        """
        return self.csr.to_dense()
