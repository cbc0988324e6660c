/*!
\ingroup PkgIntrinsicSimplificationConcepts
\cgalConcept

\brief A priority queue whose elements are reached through handles: the part of the mutable
interface of Boost.Heap that `Fast_marching_3` calls.

A model is a class template instance `Heap` with a value type `Value` and a comparator `Compare`,
obtained from a <b>heap selector</b>: a class `Selector` with a member alias template
\code
template <class Value, class Compare> using heap = ...;   // a model of MutableHeap
\endcode
used as `typename Selector::template heap<Value, Compare>`. `Fast_marching_3` takes the selector
as its `HeapSelector` parameter, and `Farthest_point_sampler_3` passes its own `HeapSelector` on to
its solver. The package provides `D_ary_heap_selector<Arity>`, `Pairing_heap_selector` and
`Fibonacci_heap_selector`; `Default_heap_selector` names the default. (The sampler's heap of tiles
is a 4-ary Boost.Heap of its own, whatever the selector.)

<b>Order.</b> `Compare` is a strict weak ordering, default-constructed by the heap;
`Compare(a, b)` is true when `a` is below `b` (served after `b`). `top()` is an element `t` for
which `Compare(t, u)` is false for every element `u` (Boost.Heap is a max-heap for `Compare`).
To reverse an order swap the arguments, `c(b, a)`, never negate it, `!c(a, b)`: the negation is
true for equivalent elements, is not a strict weak ordering, and breaks the heap invariants. (The
same rule as for `<CGAL/Modifiable_priority_queue.h>`.) The narrow band of `Fast_marching_3` orders
its entries by time, then node index, a total order: every model pops the nodes in the same order,
and all give identical times (tested in `test/test_fast_marching.cpp`).

<b>Handles.</b> `Fast_marching_3` keeps one `handle_type` per node in a `std::vector`, filled with
default-constructed handles, and one bit per node telling whether the node is in the heap: a
handle is used only while its element is in the heap, and handles are never compared, so a
default-constructed handle may be singular (the mutable d-ary heap's wraps a `std::list`
iterator). A handle stays valid until its element is popped, or the heap is cleared.

<b>Heaps without handles.</b> When `push()` returns `void`, `Fast_marching_3` uses neither
`handle_type` nor `increase()`: where a time goes down it pushes a second entry, and skips an
entry at the top whose time is no longer its node's. `Lazy_d_ary_heap_selector<Arity>` gives such
a heap (an immutable `boost::heap::d_ary_heap`): it has every member below but `handle_type` and
`increase()`.

\cgalHasModel `boost::heap::d_ary_heap<Value, boost::heap::arity<Arity>, boost::heap::mutable_<true>, boost::heap::compare<Compare> >` (from `D_ary_heap_selector<Arity>`; without `mutable_<true>` a d-ary heap has no handles)
\cgalHasModel `boost::heap::pairing_heap<Value, boost::heap::compare<Compare> >` (from `Pairing_heap_selector`)
\cgalHasModel `boost::heap::fibonacci_heap<Value, boost::heap::compare<Compare> >` (from `Fibonacci_heap_selector`)
*/
class MutableHeap
{
public:
  /// \name Types
  /// @{

  /// The element type (`Value`).
  typedef unspecified_type value_type;

  /// The handle to an element returned by `push()`: default-constructible and copy-assignable.
  typedef unspecified_type handle_type;

  /// @}

  /// \name Creation
  /// @{

  /// An empty heap.
  MutableHeap();

  /// @}

  /// \name Operations
  /// @{

  /// Inserts `v` and returns its handle.
  handle_type push(const value_type& v);

  /// The top element (see the order above). Precondition: `!empty()`.
  const value_type& top() const;

  /// Removes the top element. Its handle becomes invalid. Precondition: `!empty()`.
  void pop();

  /// Whether the heap is empty.
  bool empty() const;

  /// Removes all the elements. All handles become invalid.
  void clear();

  /// Replaces the element of `h` by `v`, which is not below it (`Compare(old, v)` or
  /// equivalence): the element moves toward the top. `Fast_marching_3` calls it when the time
  /// of a node in the narrow band decreases, since its comparator puts smaller times on top.
  void increase(handle_type h, const value_type& v);

  /// @}
};
