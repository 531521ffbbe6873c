"""A CSR weight's product and its sparse backward (compiler/sparse.py) against dense arithmetic."""

import torch

from ncap_graph import compile_circuit
from ncap_graph.compiler.sparse import Pattern, SparseWeight, csr_layout


def _random_weight(n: int, m: int, entries: int, seed: int) -> tuple[SparseWeight, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    key = torch.unique(torch.randint(0, n * m, (entries,), generator=g))
    crow, col, _ = csr_layout(key // m, key % m, n, m)
    values = torch.randn(len(key), generator=g, dtype=torch.float64, requires_grad=True)
    return SparseWeight(values, Pattern.of(crow, col, (n, m))), values


def test_the_transpose_layout_lists_each_entry_once_in_column_order():
    weight, values = _random_weight(7, 5, 20, seed=0)
    p = weight.pattern
    dense = weight.to_dense().detach()
    transposed = torch.sparse_csr_tensor(p.t_crow, p.t_col, values.detach()[p.t_order], (5, 7), check_invariants=True).to_dense()
    assert torch.equal(transposed, dense.T)
    assert sorted(p.t_order.tolist()) == list(range(len(values)))


def test_product_and_gradients_match_dense_and_pass_gradcheck():
    weight, values = _random_weight(9, 6, 25, seed=1)
    x = torch.randn(6, 4, dtype=torch.float64, requires_grad=True)
    bias = torch.randn(9, 1, dtype=torch.float64)
    y = weight.addmm(bias, x)
    dense = weight.to_dense()
    torch.testing.assert_close(y, bias + dense @ x)
    grad = torch.randn(9, 4, dtype=torch.float64)
    got = torch.autograd.grad(y, (values, x), grad)
    want = torch.autograd.grad(bias + dense @ x, (values, x), grad)
    for a, b in zip(got, want, strict=True):
        torch.testing.assert_close(a, b)
    assert torch.autograd.gradcheck(lambda v, z: SparseWeight(v, weight.pattern).mm(z), (values, x))


def test_without_autograd_the_product_writes_into_the_buffers_it_is_given():
    weight, _ = _random_weight(5, 4, 12, seed=2)
    x, out, drive = torch.randn(4, 3, dtype=torch.float64), torch.empty(5, 3, dtype=torch.float64), torch.ones(5, 3)
    with torch.no_grad():
        expected = weight.to_dense() @ x
        assert weight.mm(x, out=out) is out
        torch.testing.assert_close(out, expected)
        drive = drive.double()
        assert weight.addmm(drive, x, inplace=True) is drive
        torch.testing.assert_close(drive, 1 + expected)


def test_backpropagation_through_time_on_a_connectome_agrees_between_csr_and_dense():
    """The motor circuit (leaky neurons on substeps, gap junctions, CSR layers): 6 control steps unrolled."""
    def gradient(execution: str) -> torch.Tensor:
        module = compile_circuit("connectomes/celegans_motor.yaml", joints=3, execution=execution).module.double()
        x0 = module.encode(torch.linspace(-1, 1, 12, dtype=torch.float64).reshape(4, 3), torch.zeros(4, 1))
        with module.shared_weights():
            state, loss = module.initial_state(4), 0
            for _ in range(6):
                y, state = module.step(x0, state)
                loss = loss + (y * torch.arange(1.0, y.shape[1] + 1, dtype=torch.float64)).sum()
        loss.backward()
        assert module.theta.grad.abs().sum() > 0
        return module.theta.grad

    sparse, dense = gradient("sparse"), gradient("dense")
    torch.testing.assert_close(sparse, dense, rtol=1e-9, atol=1e-12)
