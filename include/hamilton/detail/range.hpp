// hamilton/detail/range.hpp: contiguous ranges, as the batch rotate, mean and align_vectors take
// them. Not public API. Layer 1 detail: standard headers only.
#pragma once

#include <concepts>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace hamilton::detail {

// A contiguous range of E: a built-in array, or data() and size() as std::span, std::vector and
// std::array have. (Not std::span itself: <span> alone made the umbrella header 15% slower to
// compile under GCC 12.)
template<class R, class E> concept contiguous_range_of =
    (std::is_array_v<R> && std::is_convertible_v<std::remove_extent_t<R>*, E*>) || requires(R& r) {
      { r.data() } -> std::convertible_to<E*>;
      { r.size() } -> std::convertible_to<std::size_t>;
    };
template<class R> constexpr auto* range_data(R& r) {
  if constexpr (std::is_array_v<R>) return r + 0;
  else return r.data();
}
template<class R> constexpr std::size_t range_size(const R& r) {
  if constexpr (std::is_array_v<R>) return std::extent_v<R>;
  else return std::size_t(r.size());
}
// The element type of a contiguous range, without const (quaternion<double> for a
// std::span<const quaternion<double>>, a std::vector<quaternion<double>> or a quaternion<double>[4]),
// for deducing a scalar type; no member `type` for other types, so that a constraint on it fails
// without a hard error.
template<class R> struct range_value {};
template<class R> requires std::is_array_v<R> struct range_value<R> {
  using type = std::remove_cv_t<std::remove_extent_t<R>>;
};
template<class R> requires(!std::is_array_v<R> && requires(R& r) {
  *r.data();
  r.size();
}) struct range_value<R> {
  using type = std::remove_cvref_t<decltype(*std::declval<R&>().data())>;
};
template<class R> using range_value_t = typename range_value<R>::type;

// The scalar T of a range whose elements are Template<T> (quaternion<T>, vec3<T>); no member
// `type` otherwise.
template<class E, template<class> class Template> struct element_scalar {};
template<class T, template<class> class Template> struct element_scalar<Template<T>, Template> {
  using type = T;
};
template<class R, template<class> class Template> concept range_of_template =
    requires { typename element_scalar<range_value_t<const R>, Template>::type; } &&
    contiguous_range_of<const R, const range_value_t<const R>>;
template<class R, template<class> class Template>
using range_element_scalar_t = typename element_scalar<range_value_t<const R>, Template>::type;

}  // namespace hamilton::detail
