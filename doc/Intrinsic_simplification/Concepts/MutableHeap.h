/*!
\ingroup PkgIntrinsicSimplificationConcepts
\cgalConcept

\brief A priority queue whose elements are reached through handles: the mutable interface of
Boost.Heap, restricted to the members listed here.

A model is a class template instance `Heap` with a value type `Value` and a comparator `Compare`,
obtained from a <b>heap selector</b>: a class `Selector` with a member alias template
\code
template <class Value, class Compare> using heap = ...;   // a model of MutableHeap
\endcode
used as `typename Selector::template heap<Value, Compare>`. `Fast_marching_3` takes the selector
as its `HeapSelector` parameter. The package provides `D_ary_heap_selector<Arity>`,
`Pairing_heap_selector` and `Fibonacci_heap_selector`; `Default_heap_selector` names the default.

<b>Order.</b> `Compare` is a strict weak ordering, default-constructed by the heap;
`Compare(a, b)` is true when `a` is below `b` (served after `b`). `top()` is an element `t` for
which `Compare(t, u)` is false for every element `u` (Boost.Heap is a max-heap for `Compare`).
To reverse an order swap the arguments, `c(b, a)`, never negate it, `!c(a, b)`: the negation is
true for equivalent elements, is not a strict weak ordering, and breaks the heap invariants. (The
same rule as for `<CGAL/Modifiable_priority_queue.h>`.) The narrow band of `Fast_marching_3` orders
its entries by time, then node index, a total order: every model pops the nodes in the same order,
and all give identical times (tested in `test/test_fast_marching.cpp`).

<b>Handles.</b> `Fast_marching_3` keeps one `handle_type` per node in a `std::vector`, a
default-constructed handle meaning "not in the heap", and resets the entry to `handle_type()` when
the node is popped. This needs a default-constructed handle that compares equal to another
default-constructed handle and unequal to every handle returned by `push()`. A handle stays valid
until its element is popped or erased, or the heap is cleared.

Which members are used: `Fast_marching_3` calls `push()`, `top()`, `pop()`, `empty()`, `clear()`
and `increase()`. `size()`, `update()` and `erase()` complete the concept for heaps whose entries
are reordered in both directions or removed (the farthest-point heap of paper section 3.1 removes
obsolete entries); the three Boost.Heap models below provide all of them.

\cgalHasModel `boost::heap::d_ary_heap<Value, boost::heap::arity<Arity>, boost::heap::mutable_<true>, boost::heap::compare<Compare> >` (from `D_ary_heap_selector<Arity>`; without `mutable_<true>` a d-ary heap has no handles)
\cgalHasModel `boost::heap::pairing_heap<Value, boost::heap::compare<Compare> >` (from `Pairing_heap_selector`)
\cgalHasModel `boost::heap::fibonacci_heap<Value, boost::heap::compare<Compare> >` (from `Fibonacci_heap_selector`)

\note The handle of the mutable d-ary heap wraps a `std::list` iterator, and a default-constructed
one is a singular iterator. libstdc++ compares it as a null pointer, but its debug mode
(`_GLIBCXX_DEBUG`) aborts on comparing it with a valid iterator, so `Fast_marching_3` with
`D_ary_heap_selector` does not run in that mode; the pairing and Fibonacci heaps (node pointers) do.
*/
class MutableHeap
{
public:
  /// \name Types
  /// @{

  /// The element type (`Value`).
  typedef unspecified_type value_type;

  /// The handle to an element returned by `push()`: default-constructible, copyable, and
  /// equality-comparable, with the default-constructed value distinct from every valid handle.
  typedef unspecified_type handle_type;

  /// An unsigned integral type.
  typedef unspecified_type size_type;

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

  /// The number of elements.
  size_type size() const;

  /// Removes all the elements. All handles become invalid.
  void clear();

  /// Replaces the element of `h` by `v`, which is not below it (`Compare(old, v)` or
  /// equivalence): the element moves toward the top. `Fast_marching_3` calls it when the time
  /// of a node in the narrow band decreases, since its comparator puts smaller times on top.
  void increase(handle_type h, const value_type& v);

  /// Replaces the element of `h` by `v`, in either direction.
  void update(handle_type h, const value_type& v);

  /// Removes the element of `h`. `h` becomes invalid.
  void erase(handle_type h);

  /// @}
};
